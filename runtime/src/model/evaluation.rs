//! The generated matrices, the payload point and the links' peak deflections at one state
//! (`flexarm eval`), for cross-checks against other derivations.

use super::GeneratedModel;
use crate::model::deflection::{LinkDeflection, LinkPeak};
use serde::Serialize;

/// The matrices at one state. Key names are a stable interface.
#[derive(Debug, Serialize)]
pub struct Evaluation {
    /// Model name.
    pub model: &'static str,
    /// Coordinate names in ζ order.
    pub coordinates: Vec<&'static str>,
    /// The state ζ.
    pub zeta: Vec<f64>,
    /// The rates ζ̇.
    pub zeta_dot: Vec<f64>,
    /// Mass matrix without payload.
    #[serde(rename = "M0")]
    pub m0: Vec<Vec<f64>>,
    /// Payload regressor of the mass matrix.
    #[serde(rename = "Cm")]
    pub cm: Vec<Vec<f64>>,
    /// Coriolis matrix without payload.
    #[serde(rename = "H0")]
    pub h0: Vec<Vec<f64>>,
    /// Payload regressor of the Coriolis matrix.
    #[serde(rename = "CH")]
    pub ch: Vec<Vec<f64>>,
    /// Stiffness matrix.
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    /// Payload point r_p(ζ) (m), [x, y].
    pub payload_position: Vec<f64>,
    /// Its Jacobian J_p = ∂r_p/∂ζ, two rows (x, y) of one entry per coordinate.
    pub payload_jacobian: Vec<Vec<f64>>,
    /// Link lengths l (m), in link order.
    pub link_lengths: Vec<f64>,
    /// The largest deflection of each flexible link at ζ, in link order (docs/model.md §1.6).
    pub link_deflection: Vec<LinkPeak>,
    /// The payload mass M and H are evaluated at, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub payload: Option<f64>,
    /// M = M0 + m·Cm at the payload.
    #[serde(rename = "M", skip_serializing_if = "Option::is_none")]
    pub m: Option<Vec<Vec<f64>>>,
    /// H = H0 + m·CH at the payload.
    #[serde(rename = "H", skip_serializing_if = "Option::is_none")]
    pub h: Option<Vec<Vec<f64>>>,
}

/// A state vector that does not fit the model.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EvalError {
    /// Wrong number of values.
    #[error("{arg}: model {model} needs {expected} comma-separated numbers ({names}), got {got}")]
    WrongLength {
        /// The argument.
        arg: &'static str,
        /// The model.
        model: &'static str,
        /// Values needed.
        expected: usize,
        /// Values given.
        got: usize,
        /// Coordinate names.
        names: String,
    },
    /// A value that is NaN or infinite.
    #[error("{arg}: value {} ({name}) must be finite, got {value}", .index + 1)]
    NotFinite {
        /// The argument.
        arg: &'static str,
        /// Position in the vector, from 0 (shown from 1).
        index: usize,
        /// Coordinate name.
        name: &'static str,
        /// The value.
        value: f64,
    },
    /// A payload mass that is negative or not finite.
    #[error("--payload: must be a finite mass >= 0 kg, got {0}")]
    Payload(f64),
}

fn to_array<M: GeneratedModel<N>, const N: usize>(
    arg: &'static str,
    v: &[f64],
) -> Result<[f64; N], EvalError> {
    let a: [f64; N] = v.try_into().map_err(|_| EvalError::WrongLength {
        arg,
        model: M::NAME,
        expected: N,
        got: v.len(),
        names: M::COORDINATES.join(","),
    })?;
    if let Some(index) = a.iter().position(|x| !x.is_finite()) {
        return Err(EvalError::NotFinite {
            arg,
            index,
            name: M::COORDINATES[index],
            value: a[index],
        });
    }
    Ok(a)
}

fn rows<const N: usize>(m: &[[f64; N]; N]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

/// `a + m·b` entry by entry.
fn at_payload<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N], m: f64) -> Vec<Vec<f64>> {
    a.iter()
        .zip(b)
        .map(|(ra, rb)| ra.iter().zip(rb).map(|(x, y)| x + m * y).collect())
        .collect()
}

/// Evaluates M0, Cm, H0, CH, K, r_p, J_p and the links' peak deflections of model `M` at
/// (ζ, ζ̇), and M, H at `payload` if given.
pub fn evaluate<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64],
    zeta_dot: &[f64],
    payload: Option<f64>,
) -> Result<Evaluation, EvalError> {
    if let Some(m) = payload.filter(|m| !(m.is_finite() && *m >= 0.0)) {
        return Err(EvalError::Payload(m));
    }
    let z = to_array::<M, N>("--zeta", zeta)?;
    let zd = to_array::<M, N>("--zeta-dot", zeta_dot)?;
    let trig = M::trig(&z);
    let (mut m0, mut cm, mut h0, mut ch) =
        ([[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N], [[0.0; N]; N]);
    M::mass_matrix(&z, &trig, &mut m0, &mut cm);
    M::coriolis_matrix(&z, &zd, &trig, &mut h0, &mut ch);
    let mut k = [[0.0; N]; N];
    for (i, row) in k.iter_mut().enumerate() {
        row[i] = M::STIFFNESS[i];
    }
    let rp = M::payload_position(&z, &trig);
    let mut jp = [[0.0; N]; 2];
    M::payload_jacobian(&z, &trig, &mut jp);
    let deflection = LinkDeflection::new::<M, N>();
    let mut peaks = vec![LinkPeak::default(); deflection.flexible_links()];
    deflection.peaks(&z[M::BASE + M::JOINTS..], &mut peaks);
    Ok(Evaluation {
        model: M::NAME,
        coordinates: M::COORDINATES.to_vec(),
        zeta: z.to_vec(),
        zeta_dot: zd.to_vec(),
        m0: rows(&m0),
        cm: rows(&cm),
        h0: rows(&h0),
        ch: rows(&ch),
        k: rows(&k),
        payload_position: rp.to_vec(),
        payload_jacobian: jp.iter().map(|r| r.to_vec()).collect(),
        link_lengths: M::LINK_LENGTHS.to_vec(),
        link_deflection: peaks,
        payload,
        m: payload.map(|p| at_payload(&m0, &cm, p)),
        h: payload.map(|p| at_payload(&h0, &ch, p)),
    })
}
