//! Numerical kernels: the plant's fixed-size LDLᵀ, the integrators, the CARE solver.

pub mod cholesky;
pub mod integrator;
pub mod riccati;
