//! The continuous algebraic Riccati equation AᵀP + PA − PBR⁻¹BᵀP + Q = 0 of the fast
//! subsystem's LQR (paper eq. 45, docs/model.md §5): the stabilising P by the structure-preserving
//! doubling algorithm (SDA; Chu, Fan & Lin, Linear Algebra Appl. 396, 2005), refined and warm
//! started by Newton's method on the residual (Kleinman, IEEE TAC 13, 1968). Fixed sizes, no
//! allocation; every answer is verified (residual, P ≻ 0, A − BK Hurwitz) before it is returned.

// Index loops state the dense kernels directly; negated comparisons make NaN count as failure.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{ArrayStorage, Cholesky, SMatrix};

/// Largest accepted relative residual ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F / ‖Q‖_F.
pub const TOLERANCE: f64 = 1e-9;

/// Newton steps aim this much below [`TOLERANCE`], so that warm and cold answers agree closely.
const NEWTON_TARGET: f64 = TOLERANCE / 4.0;
/// Doubling steps: each squares the convergence factor, so 64 covers any non-critical problem.
const MAX_DOUBLINGS: usize = 64;
/// Relative change of H_k at which the (quadratically converging) doubling stops.
const DOUBLING_TOL: f64 = 1e-8;
/// Newton steps for a refinement or a warm start.
const MAX_NEWTON: usize = 12;
/// Newton steps from the regularised start of an undetectable problem (Kleinman converges
/// monotonically from any stabilising gain, but may start slowly).
const MAX_NEWTON_FAR: usize = 60;
/// P with an LDLᵀ pivot below this times its largest diagonal entry counts as singular.
const SINGULAR_P: f64 = 1e-10;
/// R counts as numerically singular when a Cholesky pivot keeps less than this fraction of its
/// diagonal entry (a condition number after diagonal scaling above ~1e12: R⁻¹, and so the
/// gain, would have fewer than four correct digits). Invariant under diagonal scaling of R.
const SINGULAR_R: f64 = 1e-12;
/// Q counts as indefinite when an eigenvalue is below −this·n·max|Qᵢⱼ|: that is the size of
/// the eigenvalue shift the symmetry test already accepts (asymmetry up to 1e-12·max|Qᵢⱼ|).
const INDEFINITE_Q: f64 = 1e-12;
/// Levels of Smith's doubling kept (S^(2^k) must fall below 1e-8 by then: 1 − ρ(S) ≳ 1e-8).
const SMITH_LEVELS: usize = 32;

type Mat<const R: usize, const C: usize> = SMatrix<f64, R, C>;

/// The stabilising solution of the CARE and its LQR gain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CareSolution<const NX: usize, const NU: usize> {
    /// The stabilising, symmetric positive definite solution P.
    pub p: SMatrix<f64, NX, NX>,
    /// K = R⁻¹BᵀP: u = −Kx makes A − BK Hurwitz.
    pub k: SMatrix<f64, NU, NX>,
    /// Relative residual ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F / ‖Q‖_F (over ‖PBR⁻¹BᵀP‖_F if Q = 0).
    pub residual: f64,
    /// Doubling steps plus Newton steps taken (a warm start that needed none reports 0).
    pub iterations: usize,
}

/// Why no verified stabilising solution was returned.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RiccatiError {
    /// An entry of A, B, Q or R is NaN or infinite.
    #[error("{argument} has a non-finite entry")]
    NonFinite { argument: &'static str },
    /// Q or R differs from its transpose by more than rounding.
    #[error("{argument} is not symmetric")]
    NotSymmetric { argument: &'static str },
    /// `"R"`: the input weight is not positive definite, or numerically singular (a Cholesky
    /// pivot below 1e-12 of its diagonal entry, or R⁻¹Bᵀ overflows). `"P"`: the stabilising
    /// solution is only semidefinite (a stable mode unobservable from Q; an LDLᵀ pivot below
    /// 1e-10·max Pᵢᵢ).
    #[error("{matrix} is not positive definite")]
    NotPositiveDefinite { matrix: &'static str },
    /// `"Q"`: the state weight has a negative eigenvalue beyond rounding (below
    /// −1e-12·n·max|Qᵢⱼ|), so xᵀQx is no cost and a "solution" would be no LQR gain.
    #[error("{matrix} is not positive semidefinite")]
    NotPositiveSemidefinite { matrix: &'static str },
    /// A matrix the method inverts is numerically singular: A − γI or W_γ for every shift tried,
    /// I + G_k H_k, or, in a Newton step, A − BK − γI (or A − BK is not Hurwitz there).
    #[error("numerically singular {step}")]
    Singular { step: &'static str },
    /// The doubling did not settle in its step limit (`residual` NaN), or Newton refinement could
    /// not bring the residual below [`TOLERANCE`] (Hamiltonian eigenvalues near the imaginary axis).
    #[error("no convergence after {iterations} iterations (relative residual {residual:e})")]
    NoConvergence { iterations: usize, residual: f64 },
    /// No stabilising solution: (A, B) is not stabilisable (the doubling diverges), or the
    /// Hamiltonian has imaginary-axis eigenvalues (e.g. an undamped mode that Q does not see),
    /// so the computed A − BK fails the Hurwitz test.
    #[error("no stabilising solution found after {iterations} iterations")]
    NotStabilising { iterations: usize },
}

/// The stabilising solution of AᵀP + PA − PBR⁻¹BᵀP + Q = 0 from scratch, by SDA.
///
/// Q and R must be symmetric, Q positive semidefinite and R positive definite, every entry
/// finite (each is checked: see [`RiccatiError`]). If (Q, A) is not detectable, SDA may find a
/// non-stabilising solution; the solver then restarts Newton's method from the solution for
/// Q + δI, which is stabilising, and returns the stabilising P if it is positive definite.
pub fn solve_care<const NX: usize, const NU: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<CareSolution<NX, NU>, RiccatiError> {
    dispatch(a, b, q, r, None)
}

/// As [`solve_care`], by Newton's method from a nearby solution (gain scheduling); falls back to
/// the cold solve if that does not converge to a verified stabilising solution.
pub fn solve_care_warm<const NX: usize, const NU: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
    previous: &CareSolution<NX, NU>,
) -> Result<CareSolution<NX, NU>, RiccatiError> {
    dispatch(a, b, q, r, Some(&previous.p))
}

type Solved<const NX: usize, const NU: usize> = Result<CareSolution<NX, NU>, RiccatiError>;

/// Runs the solver compiled for AVX-512 where the CPU has it (the 8×8 kernels then fit in
/// registers: about 2× faster); the operations, and so the results, are bit for bit the same.
fn dispatch<const NX: usize, const NU: usize>(
    a: &Mat<NX, NX>,
    b: &Mat<NX, NU>,
    q: &Mat<NX, NX>,
    r: &Mat<NU, NU>,
    previous: Option<&Mat<NX, NX>>,
) -> Solved<NX, NU> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the CPU supports AVX-512F, checked just above.
        return unsafe { solve_avx512(a, b, q, r, previous) };
    }
    solve(a, b, q, r, previous)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn solve_avx512<const NX: usize, const NU: usize>(
    a: &Mat<NX, NX>,
    b: &Mat<NX, NU>,
    q: &Mat<NX, NX>,
    r: &Mat<NU, NU>,
    previous: Option<&Mat<NX, NX>>,
) -> Solved<NX, NU> {
    solve(a, b, q, r, previous)
}

/// Warm start if asked for and it succeeds, else the cold solve. Everything it calls on the
/// common paths is `#[inline(always)]`, so that [`solve_avx512`] compiles all of it for AVX-512.
#[inline(always)]
fn solve<const NX: usize, const NU: usize>(
    a: &Mat<NX, NX>,
    b: &Mat<NX, NU>,
    q: &Mat<NX, NX>,
    r: &Mat<NU, NU>,
    previous: Option<&Mat<NX, NX>>,
) -> Solved<NX, NU> {
    let problem = Problem::new(a, b, q, r)?;
    if let Some(p0) = previous {
        if let Some(solution) = problem.warm(p0) {
            return Ok(solution);
        }
    }
    problem.cold()
}

/// The validated data of one equation.
struct Problem<const NX: usize, const NU: usize> {
    a: Mat<NX, NX>,
    at: Mat<NX, NX>,
    b: Mat<NX, NU>,
    q: Mat<NX, NX>,
    /// G = BR⁻¹Bᵀ.
    g: Mat<NX, NX>,
    /// L⁻¹Bᵀ with R = LLᵀ, so that PGP = (L⁻¹BᵀP)ᵀ(L⁻¹BᵀP).
    lbt: Mat<NU, NX>,
    /// R⁻¹Bᵀ, so that K = R⁻¹BᵀP.
    rbt: Mat<NU, NX>,
    a_norm: f64,
    q_norm: f64,
}

/// The residual at some P and the pieces the checks reuse.
struct Eval<const NX: usize> {
    /// AᵀP + PA − PGP + Q.
    res: Mat<NX, NX>,
    /// AᵀP.
    s: Mat<NX, NX>,
    /// PGP.
    pgp: Mat<NX, NX>,
    /// Relative residual.
    r: f64,
}

impl<const NX: usize, const NU: usize> Problem<NX, NU> {
    #[inline(always)]
    fn new(
        a: &Mat<NX, NX>,
        b: &Mat<NX, NU>,
        q: &Mat<NX, NX>,
        r: &Mat<NU, NU>,
    ) -> Result<Self, RiccatiError> {
        finite(a, "A")?;
        finite(b, "B")?;
        finite(q, "Q")?;
        finite(r, "R")?;
        symmetric(q, "Q")?;
        symmetric(r, "R")?;
        let (q, r) = (sym(q), sym(r));
        semidefinite(&q, "Q")?;
        let not_pd = RiccatiError::NotPositiveDefinite { matrix: "R" };
        let chol = Cholesky::new(r).ok_or(not_pd)?;
        let l = chol.l();
        if (0..NU).any(|k| !(l[(k, k)] * l[(k, k)] > SINGULAR_R * r[(k, k)])) {
            return Err(not_pd);
        }
        let lbt = l.solve_lower_triangular(&b.transpose()).ok_or(not_pd)?;
        let rbt = chol.solve(&b.transpose());
        if !(fro(&lbt) + fro(&rbt)).is_finite() {
            return Err(not_pd);
        }
        let g = sym(&mul(&lbt.transpose(), &lbt));
        Ok(Problem {
            a: *a,
            at: a.transpose(),
            b: *b,
            q,
            g,
            lbt,
            rbt,
            a_norm: fro(a),
            q_norm: fro(&q),
        })
    }

    /// SDA, then verification; if that fails, the regularised restart.
    #[inline(always)]
    fn cold(&self) -> Solved<NX, NU> {
        let gamma = shift(&self.a, &self.g, &self.q);
        let (p, doublings) = sda(&self.a, &self.g, &self.q, gamma)?;
        let ev = self.evaluate(&p);
        match self.finish(p, ev, doublings) {
            Ok(solution) => Ok(solution),
            Err(first) => self.regularised(gamma, doublings).map_err(|_| first),
        }
    }

    /// SDA needs (Q, A) detectable; without it, it can converge to a non-stabilising solution.
    /// The solution for Q + δI is stabilising, and Newton (Kleinman) from it converges to the
    /// stabilising solution for Q where one exists.
    #[inline(never)]
    fn regularised(&self, gamma: f64, doublings: usize) -> Solved<NX, NU> {
        let delta = if self.q_norm > 0.0 {
            1e-2 * self.q_norm
        } else {
            1.0
        };
        let q_reg = self.q + Mat::<NX, NX>::identity() * delta;
        let (p, more) = sda(&self.a, &self.g, &q_reg, gamma)?;
        let ev = self.evaluate(&p);
        let (p, ev, steps) = self.newton(p, ev, MAX_NEWTON_FAR)?;
        self.finish(p, ev, doublings + more + steps)
    }

    /// Newton from `p0`, verified; `None` if it fails. Kleinman's theorem needs A − GP₀ Hurwitz;
    /// testing that first costs about as much as the steps, and `finish` rejects any other limit.
    #[inline(always)]
    fn warm(&self, p0: &Mat<NX, NX>) -> Option<CareSolution<NX, NU>> {
        if !fro(p0).is_finite() {
            return None;
        }
        let p0 = sym(p0);
        let ev = self.evaluate(&p0);
        let (p, ev, steps) = self.newton(p0, ev, MAX_NEWTON).ok()?;
        self.finish(p, ev, steps).ok()
    }

    /// AᵀP + PA − PGP + Q and its relative size.
    #[inline(always)]
    fn evaluate(&self, p: &Mat<NX, NX>) -> Eval<NX> {
        let y = mul(&self.lbt, p);
        let pgp = mul(&y.transpose(), &y);
        let s = mul(&self.at, p);
        let res = s + s.transpose() - pgp + self.q;
        let scale = if self.q_norm > 0.0 {
            self.q_norm
        } else {
            let n = fro(&pgp);
            if n > 0.0 {
                n
            } else {
                1.0
            }
        };
        let r = fro(&res) / scale;
        Eval { res, s, pgp, r }
    }

    /// Refines if needed, then checks the residual, A − BK Hurwitz and P ≻ 0.
    #[inline(always)]
    fn finish(&self, p: Mat<NX, NX>, ev: Eval<NX>, iterations: usize) -> Solved<NX, NU> {
        if !fro(&p).is_finite() {
            return Err(RiccatiError::NotStabilising { iterations });
        }
        let (p, ev, iterations) = if ev.r > TOLERANCE {
            let (p, ev, steps) = self.newton(p, ev, MAX_NEWTON)?;
            (p, ev, iterations + steps)
        } else {
            (p, ev, iterations)
        };
        if !(ev.r <= TOLERANCE) {
            return Err(RiccatiError::NoConvergence {
                iterations,
                residual: ev.r,
            });
        }
        let k = mul(&self.rbt, &p);
        let p_definite = positive_definite(&p, SINGULAR_P);
        let stable = (p_definite && self.lyapunov_certificate(&p, &ev))
            || cayley_hurwitz(&(self.a - mul(&self.b, &k)));
        if !stable {
            return Err(RiccatiError::NotStabilising { iterations });
        }
        if !p_definite {
            return Err(RiccatiError::NotPositiveDefinite { matrix: "P" });
        }
        Ok(CareSolution {
            p,
            k,
            residual: ev.r,
            iterations,
        })
    }

    /// Lyapunov's test, given P ≻ 0: −(FᵀP + PF) = 2PGP − AᵀP − PA ≻ 0 beyond rounding proves
    /// F = A − GP Hurwitz.
    #[inline(always)]
    fn lyapunov_certificate(&self, p: &Mat<NX, NX>, ev: &Eval<NX>) -> bool {
        let margin = 32.0 * NX as f64 * f64::EPSILON * (self.a_norm * fro(p) + fro(&ev.pgp));
        let m = ev.pgp * 2.0 - ev.s - ev.s.transpose() - Mat::<NX, NX>::identity() * margin;
        positive_definite(&sym(&m), 0.0)
    }

    /// Newton's method on the residual from `p`: FᵀΔ + ΔF = −Res(P), F = A − GP, each Lyapunov
    /// equation by Smith's doubling. Steps reuse the last F's doubling (chord steps) while the
    /// residual shrinks a hundredfold per fresh step, and stop at [`NEWTON_TARGET`] or at the
    /// rounding floor.
    #[inline(always)]
    fn newton(
        &self,
        mut p: Mat<NX, NX>,
        mut ev: Eval<NX>,
        max_steps: usize,
    ) -> Result<(Mat<NX, NX>, Eval<NX>, usize), RiccatiError> {
        let singular = RiccatiError::Singular {
            step: "Cayley transform of A − BK (Newton step)",
        };
        let mut smith: Option<Smith<NX>> = None;
        let mut steps = 0;
        let mut refactor = true;
        while ev.r > NEWTON_TARGET && steps < max_steps {
            let fresh = refactor;
            let lyapunov = smith.get_or_insert_with(Smith::new);
            // The first F's shift serves the nearby later ones.
            let gamma = if steps == 0 { 0.0 } else { lyapunov.gamma };
            if fresh && !lyapunov.factor(&(self.a - mul(&self.g, &p)), gamma) {
                return Err(singular);
            }
            let delta = lyapunov.solve(&(-ev.res));
            steps += 1;
            let next = sym(&(p + delta));
            let next_ev = self.evaluate(&next);
            if !fresh && !(next_ev.r < ev.r) {
                // The chord step failed: take a true Newton step from p.
                refactor = true;
                continue;
            }
            if fresh && ev.r <= TOLERANCE && !(next_ev.r < 0.5 * ev.r) {
                // At the rounding floor: keep the better of the two.
                if next_ev.r < ev.r {
                    (p, ev) = (next, next_ev);
                }
                break;
            }
            if !next_ev.r.is_finite() {
                break;
            }
            // A chord step contracts about five times less than the Newton step before it.
            refactor = if fresh {
                !(next_ev.r <= 0.01 * ev.r)
            } else {
                !(next_ev.r <= 0.1 * ev.r)
            };
            (p, ev) = (next, next_ev);
        }
        Ok((p, ev, steps))
    }
}

/// SDA for AᵀX + XA − XGX + Q = 0 (G, Q symmetric): H_k → X quadratically, at the rate of the
/// Cayley transform (λ + γ)/(λ − γ) of the closed-loop eigenvalues. Retries γ if singular.
#[inline(always)]
fn sda<const N: usize>(
    a: &Mat<N, N>,
    g: &Mat<N, N>,
    q: &Mat<N, N>,
    gamma: f64,
) -> Result<(Mat<N, N>, usize), RiccatiError> {
    let mut gamma = gamma;
    for _ in 0..4 {
        if let Some((a0, g0, h0)) = sda_start(a, g, q, gamma) {
            return sda_iterate(a0, g0, h0);
        }
        gamma *= 1.618_033_988_749_895;
    }
    Err(RiccatiError::Singular {
        step: "A − γI or W_γ (SDA start) for every shift tried",
    })
}

/// The Cayley-transformed start (Chu, Fan & Lin 2005): A_γ = A − γI,
/// W_γ = A_γᵀ + QA_γ⁻¹G, A₀ = I + 2γW_γ⁻ᵀ, G₀ = 2γA_γ⁻¹GW_γ⁻¹, H₀ = 2γW_γ⁻¹QA_γ⁻¹.
#[inline(always)]
fn sda_start<const N: usize>(
    a: &Mat<N, N>,
    g: &Mat<N, N>,
    q: &Mat<N, N>,
    gamma: f64,
) -> Option<(Mat<N, N>, Mat<N, N>, Mat<N, N>)> {
    let id = Mat::<N, N>::identity();
    let a_gamma = a - id * gamma;
    // γ near an eigenvalue of A (or of the Hamiltonian, for W_γ) would spoil the start.
    let a_inv = Lu::with_floor(&a_gamma, 1e-8 * (max_abs(a) + gamma))?.solve(&id);
    let a_inv_g = mul(&a_inv, g);
    let w = a_gamma.transpose() + mul(q, &a_inv_g);
    let w_inv = Lu::with_floor(&w, 1e-10 * max_abs(&w))?.solve(&id);
    let two_gamma = 2.0 * gamma;
    let a0 = id + w_inv.transpose() * two_gamma;
    let g0 = sym(&(mul(&a_inv_g, &w_inv) * two_gamma));
    let h0 = sym(&(mul(&w_inv, &mul(q, &a_inv)) * two_gamma));
    Some((a0, g0, h0))
}

/// Doubling: A ← A(I + GH)⁻¹A, G ← G + A(I + GH)⁻¹GAᵀ, H ← H + AᵀH(I + GH)⁻¹A.
#[inline(always)]
fn sda_iterate<const N: usize>(
    mut ak: Mat<N, N>,
    mut gk: Mat<N, N>,
    mut hk: Mat<N, N>,
) -> Result<(Mat<N, N>, usize), RiccatiError> {
    let id = Mat::<N, N>::identity();
    for it in 1..=MAX_DOUBLINGS {
        let lu = Lu::new(&(id + mul(&gk, &hk))).ok_or(RiccatiError::Singular {
            step: "I + G_k H_k (SDA)",
        })?;
        let x1 = lu.solve(&ak);
        let x2 = lu.solve(&gk);
        let at = ak.transpose();
        let g_next = sym(&(gk + mul_t(&mul(&ak, &x2), &ak)));
        let h_next = sym(&(hk + mul(&at, &mul(&hk, &x1))));
        ak = mul(&ak, &x1);
        let change = fro(&(h_next - hk));
        let size = fro(&h_next);
        // Divergence (or NaN): the stable subspace is not a graph, (A, B) is not stabilisable.
        if !(size < 1e150) || !fro(&g_next).is_finite() {
            return Err(RiccatiError::NotStabilising { iterations: it });
        }
        gk = g_next;
        hk = h_next;
        if change <= DOUBLING_TOL * size {
            return Ok((hk, it));
        }
    }
    Err(RiccatiError::NoConvergence {
        iterations: MAX_DOUBLINGS,
        residual: f64::NAN,
    })
}

/// Cayley shift: the geometric mean of |λ(A)| (from det A), or ‖A‖_F/√n if A is near singular,
/// or a scale of G and Q if A vanishes. SDA's step count depends on γ only logarithmically.
#[inline(always)]
fn shift<const N: usize>(a: &Mat<N, N>, g: &Mat<N, N>, q: &Mat<N, N>) -> f64 {
    let n = N as f64;
    let frobenius = fro(a) / n.sqrt();
    let geometric = Lu::new(a)
        .map(|lu| (-lu.d.iter().map(|d| d.abs().ln()).sum::<f64>() / n).exp())
        .unwrap_or(0.0);
    // Off by 10 %, so that an A whose eigenvalues share one modulus does not hit one.
    let mut gamma = 1.1
        * if geometric >= 1e-3 * frobenius {
            geometric
        } else {
            frobenius
        };
    let other = (fro(g) * fro(q)).sqrt() / n.sqrt();
    if !(gamma > 1e-8 * other) {
        gamma = other;
    }
    if gamma > 0.0 && gamma.is_finite() {
        gamma
    } else {
        1.0
    }
}

/// F Hurwitz iff its Cayley transform C = (F − γI)⁻¹(F + γI) has spectral radius below 1, which
/// ‖C^(2^k)‖ < 1 for some k proves (repeated squaring, kept normalised).
#[inline(never)]
fn cayley_hurwitz<const N: usize>(f: &Mat<N, N>) -> bool {
    let id = Mat::<N, N>::identity();
    let gamma = shift(f, &Mat::zeros(), &Mat::zeros());
    let Some(lu) = Lu::new(&(f - id * gamma)) else {
        return false;
    };
    let mut c = lu.solve(&(f + id * gamma));
    let mut log_scale = 0.0;
    for _ in 0..64 {
        let n = fro(&c);
        if !(n > 0.0 && n.is_finite()) {
            return n == 0.0;
        }
        c /= n;
        log_scale += n.ln();
        if log_scale < -1.0 {
            return true;
        }
        c = mul(&c, &c);
        log_scale *= 2.0;
    }
    false
}

/// LU with partial pivoting, stored so that each substitution step is one full-length column
/// update x ← x − v·x_k (no scalar stores into vectors, no variable-length loops).
struct Lu<const N: usize> {
    /// Column k: L's entries below the diagonal, zeros elsewhere.
    l: [[f64; N]; N],
    /// Column k: U's entries above the diagonal times 1/U_kk, 1 − 1/U_kk on the diagonal.
    u: [[f64; N]; N],
    /// 1/U_kk.
    d: [f64; N],
    /// Row k was swapped with row `swap[k]` at step k.
    swap: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// `None` if a pivot is below N·ε·max|mᵢⱼ| (or not finite).
    #[inline(always)]
    fn new(m: &Mat<N, N>) -> Option<Self> {
        Self::with_floor(m, N as f64 * f64::EPSILON * max_abs(m))
    }

    /// `None` if a pivot is not above `tiny`.
    #[inline(always)]
    fn with_floor(m: &Mat<N, N>, tiny: f64) -> Option<Self> {
        let mut a = m.data.0;
        let mut swap = [0; N];
        let mut d = [0.0; N];
        for k in 0..N {
            let mut p = k;
            for i in k + 1..N {
                if a[k][i].abs() > a[k][p].abs() {
                    p = i;
                }
            }
            if !(a[k][p].abs() > tiny) {
                return None;
            }
            swap[k] = p;
            if p != k {
                for col in a.iter_mut() {
                    col.swap(k, p);
                }
            }
            let inv = 1.0 / a[k][k];
            d[k] = inv;
            let mut lk = [0.0; N];
            for x in &mut a[k][k + 1..] {
                *x *= inv;
            }
            lk[k + 1..].copy_from_slice(&a[k][k + 1..]);
            for j in k + 1..N {
                let s = a[j][k];
                for i in 0..N {
                    a[j][i] -= lk[i] * s;
                }
            }
        }
        let mut l = [[0.0; N]; N];
        let mut u = [[0.0; N]; N];
        for k in 0..N {
            for i in 0..N {
                if i > k {
                    l[k][i] = a[k][i];
                } else if i < k {
                    u[k][i] = a[k][i] * d[k];
                }
            }
            u[k][k] = 1.0 - d[k];
        }
        Some(Lu { l, u, d, swap })
    }

    /// M⁻¹b; the columns of b are independent chains, interleaved for throughput.
    #[inline(always)]
    fn solve<const C: usize>(&self, b: &Mat<N, C>) -> Mat<N, C> {
        let mut x = b.data.0;
        for col in x.iter_mut() {
            for k in 0..N {
                col.swap(k, self.swap[k]);
            }
        }
        for k in 0..N {
            for col in x.iter_mut() {
                let s = col[k];
                for i in 0..N {
                    col[i] -= self.l[k][i] * s;
                }
            }
        }
        for k in (0..N).rev() {
            for col in x.iter_mut() {
                let s = col[k];
                for i in 0..N {
                    col[i] -= self.u[k][i] * s;
                }
            }
        }
        Mat::from_data(ArrayStorage(x))
    }
}

/// Smith's doubling for FᵀX + XF = C (F Hurwitz), with the squared Cayley transforms kept, so
/// that further right-hand sides for the same F (chord steps) cost two products per level:
/// S = (F + γI)(F − γI)⁻¹, X = Σⱼ (Sᵀ)ʲ C₀ Sʲ, C₀ = −2γ(F − γI)⁻ᵀ C (F − γI)⁻¹.
struct Smith<const N: usize> {
    /// (F − γI)⁻¹.
    w: Mat<N, N>,
    /// (S^(2^k))ᵀ for the levels in use.
    powers: [Mat<N, N>; SMITH_LEVELS],
    levels: usize,
    gamma: f64,
}

impl<const N: usize> Smith<N> {
    fn new() -> Self {
        Smith {
            w: Mat::zeros(),
            powers: [Mat::zeros(); SMITH_LEVELS],
            levels: 0,
            gamma: 1.0,
        }
    }

    /// Prepares F with shift γ (0: choose one); false if F − γI is singular or S^(2^k) does not
    /// become negligible (F not Hurwitz, or too weakly damped for the level limit).
    #[inline(always)]
    fn factor(&mut self, f: &Mat<N, N>, gamma: f64) -> bool {
        let id = Mat::<N, N>::identity();
        self.gamma = if gamma > 0.0 {
            gamma
        } else {
            shift(f, &Mat::zeros(), &Mat::zeros())
        };
        self.levels = 0;
        let Some(lu) = Lu::new(&(f - id * self.gamma)) else {
            return false;
        };
        self.w = lu.solve(&id);
        let mut t = mul(&(f + id * self.gamma), &self.w).transpose();
        for k in 0..SMITH_LEVELS {
            let n = fro(&t);
            if !n.is_finite() {
                return false;
            }
            // Later terms change X by about n² relative to it.
            if n < 1e-8 {
                return true;
            }
            self.powers[k] = t;
            self.levels = k + 1;
            t = mul(&t, &t);
        }
        false
    }

    #[inline(always)]
    fn solve(&self, c: &Mat<N, N>) -> Mat<N, N> {
        let mut x = mul(&self.w.transpose(), &mul(c, &self.w)) * (-2.0 * self.gamma);
        for t in &self.powers[..self.levels] {
            x += mul(t, &mul_t(&x, t));
        }
        sym(&x)
    }
}

/// a·b, by full-length column updates.
#[inline(always)]
fn mul<const R: usize, const K: usize, const C: usize>(a: &Mat<R, K>, b: &Mat<K, C>) -> Mat<R, C> {
    let (a, b) = (&a.data.0, &b.data.0);
    let mut c = [[0.0; R]; C];
    // k outermost: C accumulator columns stay in registers (j outermost compiles 7× slower).
    for k in 0..K {
        for j in 0..C {
            let s = b[j][k];
            for i in 0..R {
                c[j][i] += a[k][i] * s;
            }
        }
    }
    Mat::from_data(ArrayStorage(c))
}

/// a·bᵀ.
#[inline(always)]
fn mul_t<const R: usize, const K: usize, const C: usize>(
    a: &Mat<R, K>,
    b: &Mat<C, K>,
) -> Mat<R, C> {
    let (a, b) = (&a.data.0, &b.data.0);
    let mut c = [[0.0; R]; C];
    for k in 0..K {
        for j in 0..C {
            let s = b[k][j];
            for i in 0..R {
                c[j][i] += a[k][i] * s;
            }
        }
    }
    Mat::from_data(ArrayStorage(c))
}

/// (m + mᵀ)/2.
#[inline(always)]
fn sym<const N: usize>(m: &Mat<N, N>) -> Mat<N, N> {
    let m = &m.data.0;
    let mut out = [[0.0; N]; N];
    for j in 0..N {
        for i in 0..N {
            out[j][i] = 0.5 * (m[j][i] + m[i][j]);
        }
    }
    Mat::from_data(ArrayStorage(out))
}

/// Frobenius norm (plain loops: nalgebra's iterators do not vectorise).
#[inline(always)]
fn fro<const R: usize, const C: usize>(m: &Mat<R, C>) -> f64 {
    let mut acc = [0.0; R];
    for col in &m.data.0 {
        for i in 0..R {
            acc[i] += col[i] * col[i];
        }
    }
    acc.iter().sum::<f64>().sqrt()
}

/// Largest |mᵢⱼ| (NaN if any entry is NaN), by lanes.
#[inline(always)]
fn max_abs<const R: usize, const C: usize>(m: &Mat<R, C>) -> f64 {
    let mut acc = [0.0_f64; R];
    let mut nan = false;
    for col in &m.data.0 {
        for i in 0..R {
            acc[i] = acc[i].max(col[i].abs());
            nan |= col[i].is_nan();
        }
    }
    if nan {
        f64::NAN
    } else {
        acc.iter().fold(0.0, |s: f64, x| s.max(*x))
    }
}

/// Whether the symmetric `m` is positive definite with every LDLᵀ pivot (Gaussian elimination
/// without pivoting, by full-length column updates) above `relative`·max mᵢᵢ.
#[inline(always)]
fn positive_definite<const N: usize>(m: &Mat<N, N>, relative: f64) -> bool {
    let mut a = m.data.0;
    let floor = relative * (0..N).fold(0.0_f64, |s, k| s.max(a[k][k]));
    for k in 0..N {
        let d = a[k][k];
        if !(d > floor && d > 0.0) {
            return false;
        }
        let mut lk = [0.0; N];
        for i in k + 1..N {
            lk[i] = a[k][i] / d;
        }
        for j in k + 1..N {
            let s = a[j][k];
            for i in 0..N {
                a[j][i] -= lk[i] * s;
            }
        }
    }
    true
}

#[inline(always)]
fn finite<const R: usize, const C: usize>(
    m: &Mat<R, C>,
    argument: &'static str,
) -> Result<(), RiccatiError> {
    if m.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(RiccatiError::NonFinite { argument })
    }
}

#[inline(always)]
fn symmetric<const N: usize>(m: &Mat<N, N>, argument: &'static str) -> Result<(), RiccatiError> {
    if max_abs(&(m - m.transpose())) <= 1e-12 * max_abs(m) {
        Ok(())
    } else {
        Err(RiccatiError::NotSymmetric { argument })
    }
}

/// Whether the symmetric `q` is positive semidefinite up to rounding: every eigenvalue above
/// −[`INDEFINITE_Q`]·n·max|qᵢⱼ|, i.e. q + δI ≻ 0 (diagonal q: each entry above −δ).
#[inline(always)]
fn semidefinite<const N: usize>(q: &Mat<N, N>, argument: &'static str) -> Result<(), RiccatiError> {
    let delta = INDEFINITE_Q * N as f64 * max_abs(q);
    let diagonal = (0..N).all(|j| (0..N).all(|i| i == j || q[(i, j)] == 0.0));
    let ok = delta == 0.0
        || if diagonal {
            (0..N).all(|k| q[(k, k)] >= -delta)
        } else {
            positive_definite(&(q + Mat::<N, N>::identity() * delta), 0.0)
        };
    if ok {
        Ok(())
    } else {
        Err(RiccatiError::NotPositiveSemidefinite { matrix: argument })
    }
}
