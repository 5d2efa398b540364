//! `flexarm.Model`: a registered model's generated functions over NumPy arrays. Each takes one
//! state (N,) or a batch (K, N) and loops over the batch in Rust at the model's fixed size,
//! the interpreter released (other Python threads run meanwhile).

use crate::arrays::{array, same_count, vectors, zeros, Expected, Vectors};
use flexarm::catalog::AnyModel;
use flexarm::dynamics::batch::{JointSpaceValues, Parts};
use flexarm::sim::output::to_json;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// A registered model by name: its shape and its generated functions.
#[pyclass(frozen, module = "flexarm", name = "Model")]
pub struct Model {
    inner: &'static dyn AnyModel,
}

impl Model {
    fn expected(&self, arg: &'static str) -> Expected<'static> {
        Expected {
            arg,
            len: self.inner.shape().dof,
            names: self.inner.coordinates(),
            model: self.inner.name(),
        }
    }

    fn states<'py>(&self, arg: &'static str, obj: &Bound<'py, PyAny>) -> PyResult<Vectors<'py>> {
        vectors(obj, self.expected(arg))
    }

    /// ζ and ζ̇, one or a batch alike.
    fn state_pairs<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        zeta_dot: &Bound<'py, PyAny>,
    ) -> PyResult<(Vectors<'py>, Vectors<'py>)> {
        let z = self.states("zeta", zeta)?;
        let zd = self.states("zeta_dot", zeta_dot)?;
        same_count(&z, &zd, "zeta_dot", "zeta")?;
        Ok((z, zd))
    }

    fn dof(&self) -> usize {
        self.inner.shape().dof
    }

    /// A function of ζ whose result has `dims` axes of N per state (M: 2, ∂M/∂ζ: 3).
    fn of_states<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
        dims: usize,
        f: fn(&dyn AnyModel, &[f64], Parts<'_>),
    ) -> PyResult<Bound<'py, PyAny>> {
        let z = self.states("zeta", zeta)?;
        let m = crate::arrays::payload(payload)?;
        let (model, values) = (self.inner, z.values());
        parts(zeta.py(), z.batch, &vec![self.dof(); dims], m, |out| {
            f(model, values, out)
        })
    }

    /// A function of ζ and ζ̇ whose result has `dims` axes of N per state (H: 2, Hζ̇: 1).
    fn of_pairs<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        zeta_dot: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
        dims: usize,
        f: fn(&dyn AnyModel, &[f64], &[f64], Parts<'_>),
    ) -> PyResult<Bound<'py, PyAny>> {
        let (z, zd) = self.state_pairs(zeta, zeta_dot)?;
        let m = crate::arrays::payload(payload)?;
        let (model, zv, zdv) = (self.inner, z.values(), zd.values());
        parts(zeta.py(), z.batch, &vec![self.dof(); dims], m, |out| {
            f(model, zv, zdv, out)
        })
    }
}

/// The link (0-based) of modal coordinate `mode` (< the model's modes).
fn mode_link(modes_per_link: &[usize], mode: usize) -> usize {
    let mut first = 0;
    for (link, &m) in modes_per_link.iter().enumerate() {
        if mode < first + m {
            return link;
        }
        first += m;
    }
    unreachable!("mode {mode} is below the model's modes")
}

/// Positions along a link (m) as float64 values in C order with their shape, each finite and
/// within [0, `length`].
fn positions(x: &Bound<'_, PyAny>, length: f64, link: usize) -> PyResult<(Vec<usize>, Vec<f64>)> {
    let wanted =
        || format!("x: positions along link {link} in m, within [0, {length}] (its length)");
    let array = crate::arrays::numpy(x.py())?
        .call_method1("asarray", (x, "float64", "C"))
        .and_then(|a| Ok(a.cast_into::<numpy::PyArrayDyn<f64>>()?))
        .map_err(|e| PyValueError::new_err(format!("{}: {e}", wanted())))?;
    let dims = numpy::PyUntypedArrayMethods::shape(&array).to_vec();
    let values: Vec<f64> = numpy::PyArrayMethods::to_vec(&array)
        .map_err(|e| PyValueError::new_err(format!("{}: {e}", wanted())))?;
    if let Some(&bad) = values.iter().find(|v| !(0.0..=length).contains(*v)) {
        return Err(PyValueError::new_err(format!("{}, got {bad}", wanted())));
    }
    Ok((dims, values))
}

/// Runs `f` on the outputs: M at the payload when one is given, else the tuple (zero part,
/// payload regressor). A batch runs with the interpreter released.
fn parts<'py>(
    py: Python<'py>,
    batch: Option<usize>,
    per: &[usize],
    payload: Option<f64>,
    f: impl FnOnce(Parts<'_>) + Send,
) -> PyResult<Bound<'py, PyAny>> {
    let len = batch.unwrap_or(1) * per.iter().product::<usize>();
    match payload {
        Some(m) => {
            let mut total = zeros(len)?;
            let out = Parts::AtPayload {
                payload: m,
                total: &mut total,
            };
            if batch.is_some() {
                py.detach(|| f(out));
            } else {
                f(out);
            }
            Ok(array(py, batch, per, total))
        }
        None => {
            let (mut zero, mut regressor) = (zeros(len)?, zeros(len)?);
            let out = Parts::Split {
                zero: &mut zero,
                regressor: &mut regressor,
            };
            if batch.is_some() {
                py.detach(|| f(out));
            } else {
                f(out);
            }
            let items = [
                array(py, batch, per, zero),
                array(py, batch, per, regressor),
            ];
            Ok(PyTuple::new(py, items)?.into_any())
        }
    }
}

#[pymethods]
impl Model {
    /// The registered model `name` (see `flexarm.models()`).
    #[new]
    fn new(name: &str) -> PyResult<Self> {
        flexarm_registry::find(name)
            .map(|inner| Model { inner })
            .ok_or_else(|| {
                PyValueError::new_err(format!("name: {}", flexarm_registry::unknown(name)))
            })
    }

    /// The model's name (its model file's stem).
    #[getter]
    fn name(&self) -> &'static str {
        self.inner.name()
    }

    /// Coordinate names in ζ order.
    #[getter]
    fn coordinates(&self) -> Vec<&'static str> {
        self.inner.coordinates().to_vec()
    }

    /// The diagonal of K (N,): modal stiffness on the modal coordinates, zero elsewhere.
    #[getter]
    fn stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        array(py, None, &[self.dof()], self.inner.stiffness().to_vec())
    }

    /// N, the number of coordinates.
    #[getter(dof)]
    fn dof_getter(&self) -> usize {
        self.dof()
    }

    /// Base coordinates (3 on a free-floating base: x0, y0, θ0; 0 on a fixed one).
    #[getter]
    fn base(&self) -> usize {
        self.inner.shape().base
    }

    /// Joints (torque inputs).
    #[getter]
    fn joints(&self) -> usize {
        self.inner.shape().joints
    }

    /// Modal coordinates.
    #[getter]
    fn modes(&self) -> usize {
        self.inner.shape().modes
    }

    /// Modes of each link, in link order.
    #[getter]
    fn modes_per_link(&self) -> Vec<usize> {
        self.inner.shape().modes_per_link.to_vec()
    }

    /// Link lengths (m), in link order.
    #[getter]
    fn link_lengths(&self) -> Vec<f64> {
        self.inner.shape().link_lengths.to_vec()
    }

    /// True on a free-floating base.
    #[getter]
    fn free_floating(&self) -> bool {
        self.inner.shape().free_floating
    }

    /// The model file's rated payload (kg; inf when unset).
    #[getter]
    fn max_payload(&self) -> f64 {
        self.inner.shape().max_payload
    }

    /// Pickled by name (for multiprocessing and joblib): the model is the registry's.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, pyo3::types::PyType>, (&'static str,)) {
        (slf.get_type(), (slf.get().inner.name(),))
    }

    fn __repr__(&self) -> String {
        let s = self.inner.shape();
        format!(
            "Model({:?}: {} coordinates, {} joints, {} modes, {} base)",
            self.inner.name(),
            s.dof,
            s.joints,
            s.modes,
            if s.free_floating {
                "free-floating"
            } else {
                "fixed"
            }
        )
    }

    /// The mass matrix at ζ: M = M0 + m·Cm at `payload` m (kg), or the tuple (M0, Cm) without
    /// one. ζ (N,) gives (N, N); a batch (K, N) gives (K, N, N).
    #[pyo3(signature = (zeta, payload=None))]
    fn mass_matrix<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.of_states(zeta, payload, 2, |m, z, out| m.mass_matrix(z, out))
    }

    /// The Coriolis matrix H(ζ, ζ̇) (Christoffel form), at `payload` or as (H0, CH); (N, N) or
    /// (K, N, N).
    #[pyo3(signature = (zeta, zeta_dot, payload=None))]
    fn coriolis_matrix<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        zeta_dot: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.of_pairs(zeta, zeta_dot, payload, 2, |m, z, zd, out| {
            m.coriolis_matrix(z, zd, out)
        })
    }

    /// The Coriolis forces H(ζ, ζ̇)·ζ̇, at `payload` or as (H0·ζ̇, CH·ζ̇); (N,) or (K, N).
    #[pyo3(signature = (zeta, zeta_dot, payload=None))]
    fn coriolis_forces<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        zeta_dot: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.of_pairs(zeta, zeta_dot, payload, 1, |m, z, zd, out| {
            m.coriolis_forces(z, zd, out)
        })
    }

    /// ∂M/∂ζₖ at `payload`, or (∂M0/∂ζₖ, ∂Cm/∂ζₖ): index [k, i, j], shape (N, N, N) or
    /// (K, N, N, N).
    #[pyo3(signature = (zeta, payload=None))]
    fn mass_matrix_partials<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        payload: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.of_states(zeta, payload, 3, |m, z, out| m.mass_matrix_partials(z, out))
    }

    /// The payload point r_p(ζ) (m), [x, y]: (2,) or (K, 2).
    fn payload_position<'py>(&self, zeta: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let py = zeta.py();
        let z = self.states("zeta", zeta)?;
        let mut out = zeros(2 * z.count())?;
        let (model, values) = (self.inner, z.values());
        if z.batch.is_some() {
            py.detach(|| model.payload_position(values, &mut out));
        } else {
            model.payload_position(values, &mut out);
        }
        Ok(array(py, z.batch, &[2], out))
    }

    /// Its Jacobian J_p = ∂r_p/∂ζ (rows x, y): (2, N) or (K, 2, N); Cm = J_pᵀ J_p.
    fn payload_jacobian<'py>(&self, zeta: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let py = zeta.py();
        let z = self.states("zeta", zeta)?;
        let n = self.dof();
        let mut out = zeros(2 * n * z.count())?;
        let (model, values) = (self.inner, z.values());
        if z.batch.is_some() {
            py.detach(|| model.payload_jacobian(values, &mut out));
        } else {
            model.payload_jacobian(values, &mut out);
        }
        Ok(array(py, z.batch, &[2, n], out))
    }

    /// ζ̈ from M ζ̈ = Bτ − Hζ̇ − Kζ at payload mass `payload` (kg), τ the joint torques
    /// (joints,) or (K, joints); the model's K, no damping or disturbance. (N,) or (K, N).
    fn forward_dynamics<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        zeta_dot: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        payload: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = zeta.py();
        let (z, zd) = self.state_pairs(zeta, zeta_dot)?;
        let joints = self.inner.shape().joints;
        let names: Vec<String> = (1..=joints).map(|j| format!("tau{j}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let t = vectors(
            tau,
            Expected {
                arg: "tau",
                len: joints,
                names: &names,
                model: self.inner.name(),
            },
        )?;
        same_count(&z, &t, "tau", "zeta")?;
        let m = crate::arrays::required_payload(payload)?;
        let mut out = zeros(self.dof() * z.count())?;
        let model = self.inner;
        let (zv, zdv, tv) = (z.values(), zd.values(), t.values());
        let result = if z.batch.is_some() {
            py.detach(|| model.forward_dynamics(zv, zdv, tv, m, &mut out))
        } else {
            model.forward_dynamics(zv, zdv, tv, m, &mut out)
        };
        result.map_err(|e| match z.batch {
            Some(_) => PyValueError::new_err(format!("zeta[{}]: {}", e.index, e.source)),
            None => PyValueError::new_err(format!("zeta: {}", e.source)),
        })?;
        Ok(array(py, z.batch, &[self.dof()], out))
    }

    /// The modes with the joints held and free at joint angles `theta` (rad, default all 0),
    /// q = 0 and `payload` kg: a dict as `flexarm modes --json` prints it (per mode its
    /// `frequency` in rad/s, each link's `link_strain_energy` share, `shape` and
    /// `joint_motion`; `convergence`, the mode-count check at θ = 0, docs/model.md §1.8).
    #[pyo3(signature = (theta=None, payload=0.0))]
    fn modal_analysis<'py>(
        &self,
        py: Python<'py>,
        theta: Option<Vec<f64>>,
        payload: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let report = flexarm_cli::modes::report(self.inner, theta.as_deref(), payload)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let text = to_json(&report).map_err(|e| PyValueError::new_err(e.to_string()))?;
        py.import("json")?.call_method1("loads", (text,))
    }

    /// Modal coordinate `mode`'s (0-based, in ζ's modal order) shape φ at positions `x` (m
    /// from its link's root, any array shape, each within [0, l]): the exact eigenfunction the
    /// dynamics were derived with, shaped like `x`.
    fn mode_shape<'py>(&self, mode: usize, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let shape = self.inner.shape();
        if mode >= shape.modes {
            return Err(PyValueError::new_err(format!(
                "mode: model {} has {} modal coordinates (0 to {}), got {mode}",
                self.inner.name(),
                shape.modes,
                shape.modes.saturating_sub(1)
            )));
        }
        let link = mode_link(shape.modes_per_link, mode);
        let (dims, xs) = positions(x, shape.link_lengths[link], link)?;
        let phi = xs.iter().map(|&x| self.inner.mode_shape(mode, x)).collect();
        Ok(array(x.py(), None, &dims, phi))
    }

    /// The deflection w (m) of flexible link `link` (0-based) at positions `x` (m from its
    /// root, any array shape, each within [0, l]) for the modal coordinates of ζ:
    /// w = Σⱼ φⱼ(x) qⱼ over the link's modes. Shaped like `x`, or (K, …) for a batch.
    fn deflection<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        link: usize,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let shape = self.inner.shape();
        let flexible: Vec<String> = (0..shape.link_lengths.len())
            .filter(|&l| shape.modes_per_link[l] > 0)
            .map(|l| l.to_string())
            .collect();
        let allowed = format!("its flexible links: {}", flexible.join(", "));
        if link >= shape.link_lengths.len() {
            return Err(PyValueError::new_err(format!(
                "link: model {} has links 0 to {}, got {link}; {allowed}",
                self.inner.name(),
                shape.link_lengths.len() - 1
            )));
        }
        let modes = shape.modes_per_link[link];
        if modes == 0 {
            return Err(PyValueError::new_err(format!(
                "link: link {link} of model {} is rigid (no modes); {allowed}",
                self.inner.name()
            )));
        }
        let (dims, xs) = positions(x, shape.link_lengths[link], link)?;
        let z = self.states("zeta", zeta)?;
        let first_mode: usize = shape.modes_per_link[..link].iter().sum();
        let model = self.inner;
        // φⱼ(xᵢ) at row i, as `LinkDeflection` tabulates it (the same sums, the same order).
        let phi: Vec<f64> = xs
            .iter()
            .flat_map(|&x| (0..modes).map(move |j| model.mode_shape(first_mode + j, x)))
            .collect();
        let (n, points, q0) = (shape.dof, xs.len(), shape.base + shape.joints + first_mode);
        let mut out = zeros(points * z.count())?;
        let values = z.values();
        let fill = |out: &mut [f64]| {
            for (state, w) in values
                .chunks_exact(n)
                .zip(out.chunks_exact_mut(points.max(1)))
            {
                let q = &state[q0..q0 + modes];
                for (wi, row) in w.iter_mut().zip(phi.chunks_exact(modes)) {
                    *wi = row.iter().zip(q).map(|(p, q)| p * q).sum();
                }
            }
        };
        if z.batch.is_some() {
            zeta.py().detach(|| fill(&mut out));
        } else {
            fill(&mut out);
        }
        Ok(array(zeta.py(), z.batch, &dims, out))
    }

    /// The joint-space model at payload mass `payload` (docs/model.md §3): a dict of M* and H*
    /// (at ζ̇, zero when not given) over ν = (θ, q), and, on a model with modes, the
    /// singular-perturbation pieces at θ, θ̇ with q = 0 (paper eqs. 4–11, 43): mu, k_tilde,
    /// m_rr, h_rr, h_fr, n_rr, n_rf, n_fr, n_ff, a_f, b_f. A batch stacks each along axis 0.
    #[pyo3(signature = (zeta, payload, zeta_dot=None))]
    fn joint_space<'py>(
        &self,
        zeta: &Bound<'py, PyAny>,
        payload: &Bound<'py, PyAny>,
        zeta_dot: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let py = zeta.py();
        let z = self.states("zeta", zeta)?;
        let n = self.dof();
        let zd = match zeta_dot.filter(|o| !o.is_none()) {
            Some(obj) => {
                let zd = self.states("zeta_dot", obj)?;
                same_count(&z, &zd, "zeta_dot", "zeta")?;
                zd.values().to_vec()
            }
            None => zeros(z.values().len())?,
        };
        let m = crate::arrays::required_payload(payload)?;
        let (model, values, batch, count) = (self.inner, z.values(), z.batch, z.count());
        let evaluate = || -> Result<Vec<JointSpaceValues>, String> {
            (0..count)
                .map(|s| {
                    model
                        .joint_space(&values[s * n..(s + 1) * n], &zd[s * n..(s + 1) * n], m)
                        .map_err(|e| match batch {
                            Some(_) => format!("zeta[{s}]: {e}"),
                            None => format!("zeta: {e}"),
                        })
                })
                .collect()
        };
        let all = if z.batch.is_some() {
            py.detach(evaluate)
        } else {
            evaluate()
        }
        .map_err(PyValueError::new_err)?;
        let shape = self.inner.shape();
        joint_space_dict(py, z.batch, (shape.joints, shape.modes), &all)
    }
}

/// The pieces of every state, each stacked along a leading axis for a batch.
fn joint_space_dict<'py>(
    py: Python<'py>,
    batch: Option<usize>,
    (nr, nf): (usize, usize),
    all: &[JointSpaceValues],
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    let nv = nr + nf;
    let stack = |pick: &dyn Fn(&JointSpaceValues) -> &[f64], per: &[usize]| {
        let data: Vec<f64> = all.iter().flat_map(|v| pick(v).iter().copied()).collect();
        array(py, batch, per, data)
    };
    dict.set_item("m_star", stack(&|v| &v.m_star, &[nv, nv]))?;
    dict.set_item("h_star", stack(&|v| &v.h_star, &[nv, nv]))?;
    if nf == 0 {
        return Ok(dict);
    }
    let sp = |v: &JointSpaceValues| {
        v.singular_perturbation
            .as_ref()
            .expect("every state of a model with modes has them")
            .clone()
    };
    let pieces: Vec<_> = all.iter().map(sp).collect();
    let stack_sp =
        |pick: &dyn Fn(&flexarm::dynamics::batch::SingularPerturbationValues) -> &[f64],
         per: &[usize]| {
            let data: Vec<f64> = pieces
                .iter()
                .flat_map(|v| pick(v).iter().copied())
                .collect();
            array(py, batch, per, data)
        };
    let mu: Vec<f64> = pieces.iter().map(|p| p.mu).collect();
    match batch {
        Some(_) => dict.set_item("mu", array(py, batch, &[], mu))?,
        None => dict.set_item("mu", mu[0])?,
    }
    dict.set_item("k_tilde", stack_sp(&|p| &p.k_tilde, &[nf, nf]))?;
    dict.set_item("m_rr", stack_sp(&|p| &p.m_rr, &[nr, nr]))?;
    dict.set_item("h_rr", stack_sp(&|p| &p.h_rr, &[nr, nr]))?;
    dict.set_item("h_fr", stack_sp(&|p| &p.h_fr, &[nf, nr]))?;
    dict.set_item("n_rr", stack_sp(&|p| &p.n_rr, &[nr, nr]))?;
    dict.set_item("n_rf", stack_sp(&|p| &p.n_rf, &[nr, nf]))?;
    dict.set_item("n_fr", stack_sp(&|p| &p.n_fr, &[nf, nr]))?;
    dict.set_item("n_ff", stack_sp(&|p| &p.n_ff, &[nf, nf]))?;
    dict.set_item("a_f", stack_sp(&|p| &p.a_f, &[2 * nf, 2 * nf]))?;
    dict.set_item("b_f", stack_sp(&|p| &p.b_f, &[2 * nf, nr]))?;
    Ok(dict)
}
