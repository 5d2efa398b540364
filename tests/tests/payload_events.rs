//! Payload events against physics (docs/model.md §8): through a capture the momentum of arm +
//! target is conserved and the kinetic energy falls by exactly the closed-form loss; through a
//! release the velocities are continuous and arm + released mass keep the momentum; in a run,
//! the integrators restart at the event and the summary accounts for the exchange.

use flexarm::dynamics::impact::{capture, capture_energy_loss, payload_point, point_momentum};
use flexarm::dynamics::plant::{Disturbance, Plant, PlantWorkspace};
use flexarm::model::GeneratedModel;
use flexarm::scenario::Scenario;
use flexarm_registry::{flexarm_model_chain3, flexarm_model_shen2023};
use flexarm_registry::{run_scenario, Chain3, Shen2023};
use flexarm_tests::{mass_matrix, random_state, rng};
use nalgebra::{SMatrix, SVector};

fn plant<M: GeneratedModel<N>, const N: usize>(payload: f64) -> Plant<M, N> {
    Plant::new(payload, &[], Disturbance::None)
}

fn momentum<M: GeneratedModel<N>, const N: usize>(m: f64, z: &[f64; N], v: &[f64; N]) -> [f64; 3] {
    plant::<M, N>(m)
        .momentum(&mut PlantWorkspace::default(), z, v)
        .expect("free-floating")
}

fn kinetic<M: GeneratedModel<N>, const N: usize>(m: f64, z: &[f64; N], v: &[f64; N]) -> f64 {
    plant::<M, N>(m).kinetic_energy(&mut PlantWorkspace::default(), z, v)
}

/// Capture at random states: ζ̇⁺ against the issue's M(m⁺)ζ̇⁺ = M(m⁻)ζ̇⁻ + J_pᵀ m_t v_t solved
/// by a dense Cholesky, momentum to 1e-9, energy loss against the closed form to 1e-9.
fn capture_conserves<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(11);
    for case in 0..20 {
        let (zeta, v0) = random_state::<M, N>(&mut r);
        let carried = [0.0, 1.0, 2.5][case % 3];
        let target = 0.5 + case as f64 * 0.4;
        let vt = [0.3 - 0.05 * case as f64, 0.2 + 0.03 * case as f64];
        let mut v1 = v0;
        capture::<M, N>(
            &mut PlantWorkspace::default(),
            &zeta,
            &mut v1,
            carried,
            target,
            vt,
        )
        .expect("regular mass matrix");

        let mut jp = [[0.0; N]; 2];
        let point = payload_point::<M, N>(&zeta, &v0, &mut jp);
        let before =
            SMatrix::<f64, N, N>::from_fn(|i, j| mass_matrix::<M, N>(&zeta, carried)[i][j]);
        let after = SMatrix::<f64, N, N>::from_fn(|i, j| {
            mass_matrix::<M, N>(&zeta, carried + target)[i][j]
        });
        let rhs = before * SVector::<f64, N>::from(v0)
            + SVector::<f64, N>::from_fn(|j, _| target * (jp[0][j] * vt[0] + jp[1][j] * vt[1]));
        let dense = after.cholesky().expect("positive definite").solve(&rhs);
        let scale = dense.amax().max(1.0);
        for j in 0..N {
            assert!(
                (v1[j] - dense[j]).abs() < 1e-12 * scale,
                "{}: ζ̇⁺[{j}]",
                M::NAME
            );
        }

        let p_before = momentum::<M, N>(carried, &zeta, &v0);
        let p_target = point_momentum(target, point.position, vt);
        let p_after = momentum::<M, N>(carried + target, &zeta, &v1);
        for i in 0..3 {
            let want = p_before[i] + p_target[i];
            assert!(
                (p_after[i] - want).abs() < 1e-9,
                "{}: momentum {i}: {} vs {want}",
                M::NAME,
                p_after[i]
            );
        }

        let t_before =
            kinetic::<M, N>(carried, &zeta, &v0) + 0.5 * target * (vt[0] * vt[0] + vt[1] * vt[1]);
        let t_after = kinetic::<M, N>(carried + target, &zeta, &v1);
        let loss = capture_energy_loss::<M, N>(
            &mut PlantWorkspace::default(),
            &zeta,
            &v0,
            carried,
            target,
            vt,
        )
        .expect("regular");
        assert!(t_after <= t_before, "{}: energy rose", M::NAME);
        assert!(
            ((t_before - t_after) - loss).abs() < 1e-9 * loss.max(1e-12) + 1e-13 * t_before,
            "{}: loss {} vs closed form {loss}",
            M::NAME,
            t_before - t_after
        );
    }
}

#[test]
fn a_capture_conserves_momentum_and_dissipates_the_closed_form_energy() {
    capture_conserves::<Shen2023, { flexarm_model_shen2023::DOF }>();
    capture_conserves::<Chain3, { flexarm_model_chain3::DOF }>();
}

/// A target already moving with the payload point is taken without an impact.
fn matched_capture_is_smooth<M: GeneratedModel<N>, const N: usize>() {
    let (zeta, v0) = random_state::<M, N>(&mut rng(5));
    let mut jp = [[0.0; N]; 2];
    let vt = payload_point::<M, N>(&zeta, &v0, &mut jp).velocity;
    let mut v1 = v0;
    capture::<M, N>(&mut PlantWorkspace::default(), &zeta, &mut v1, 1.0, 5.0, vt).expect("regular");
    for j in 0..N {
        assert!((v1[j] - v0[j]).abs() < 1e-12, "{}: ζ̇[{j}]", M::NAME);
    }
    let loss =
        capture_energy_loss::<M, N>(&mut PlantWorkspace::default(), &zeta, &v0, 1.0, 5.0, vt)
            .expect("regular");
    assert!(loss.abs() < 1e-15, "{loss}");
}

#[test]
fn a_matched_capture_changes_no_velocity() {
    matched_capture_is_smooth::<Shen2023, { flexarm_model_shen2023::DOF }>();
    matched_capture_is_smooth::<Chain3, { flexarm_model_chain3::DOF }>();
}

/// A release at random states: the velocities are continuous and the arm with what it keeps,
/// plus the released mass at the payload point's velocity, has the momentum of before.
fn release_conserves<M: GeneratedModel<N>, const N: usize>() {
    let mut r = rng(23);
    for case in 0..10 {
        let (zeta, v) = random_state::<M, N>(&mut r);
        let (carried, remaining) = (6.0, [0.0, 1.0][case % 2]);
        let mut jp = [[0.0; N]; 2];
        let point = payload_point::<M, N>(&zeta, &v, &mut jp);
        let before = momentum::<M, N>(carried, &zeta, &v);
        let arm = momentum::<M, N>(remaining, &zeta, &v);
        let released = point_momentum(carried - remaining, point.position, point.velocity);
        for i in 0..3 {
            assert!(
                (arm[i] + released[i] - before[i]).abs() < 1e-9,
                "{}: momentum {i}",
                M::NAME
            );
        }
        let energy = kinetic::<M, N>(remaining, &zeta, &v)
            + 0.5 * (carried - remaining) * (point.velocity[0].powi(2) + point.velocity[1].powi(2));
        let total = kinetic::<M, N>(carried, &zeta, &v);
        assert!(
            (energy - total).abs() < 1e-12 * total,
            "{}: energy",
            M::NAME
        );
    }
}

#[test]
fn a_release_keeps_the_velocities_and_the_momentum() {
    release_conserves::<Shen2023, { flexarm_model_shen2023::DOF }>();
    release_conserves::<Chain3, { flexarm_model_chain3::DOF }>();
}

/// An open-loop run from a moving state at 1 kHz with `events`, on `model`.
fn scenario(model: &str, zeta_dot: &[f64], events: &str, duration: f64, payload: f64) -> Scenario {
    scenario_at(
        model,
        zeta_dot,
        events,
        duration,
        payload,
        1000.0,
        (1e-11, 1e-13),
    )
}

/// An open-loop run from a moving state at `rate` with `events` and the adaptive integrator at
/// tolerances `tol`, on `model`.
fn scenario_at(
    model: &str,
    zeta_dot: &[f64],
    events: &str,
    duration: f64,
    payload: f64,
    rate: f64,
    tol: (f64, f64),
) -> Scenario {
    let text = format!(
        r#"
model = "{model}"
duration = {duration:?}
control_rate = {rate:?}
output_rate = {rate:?}
[plant]
payload = {payload:?}
[integrator]
kind = "dormand-prince"
rtol = {:e}
atol = {:e}
[initial]
zeta_dot = {zeta_dot:?}
{events}
"#,
        tol.0, tol.1
    );
    Scenario::from_str(&text, "events.toml").unwrap_or_else(|e| panic!("{e}"))
}

const EVENTS: &str = r#"
[[events]]
t = 0.3
kind = "capture"
mass = 5.0
velocity = [0.4, -0.3]
[[events]]
t = 0.7
kind = "release"
remaining = 1.0
"#;

fn run_with_events(model: &str, n: usize) {
    let mut rates = vec![0.0; n];
    // Base drift and spin, joint rates and a vibrating first mode.
    for (i, x) in rates.iter_mut().enumerate() {
        *x = 0.05 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    let sc = scenario(model, &rates, EVENTS, 1.0, 1.0);
    let out = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let s = &out.summary;
    assert_eq!(s.events.len(), 2, "{model}");
    let (cap, rel) = (&s.events[0], &s.events[1]);
    assert_eq!(
        (cap.kind, cap.t, cap.payload_before, cap.payload_after),
        ("capture", 0.3, 1.0, 6.0)
    );
    assert_eq!((rel.kind, rel.t, rel.payload_after), ("release", 0.7, 1.0));
    for e in &s.events {
        assert!(
            e.momentum_error.expect("free-floating") < 1e-9,
            "{model}: {e:?}"
        );
    }
    assert!(
        cap.kinetic_energy_after < cap.kinetic_energy_before,
        "{model}"
    );
    assert!(
        (rel.kinetic_energy_after - rel.kinetic_energy_before).abs()
            < 1e-12 * rel.kinetic_energy_before,
        "{model}"
    );
    assert_eq!(rel.payload_velocity_after, rel.payload_velocity_before);
    // Arm + target + released mass over the whole run, at the integrator's tolerance.
    assert!(
        s.max_momentum_drift.expect("free-floating") < 1e-8,
        "{model}: {s:?}"
    );
    // The payload column follows the events: the row at t = 0.3 is after the capture.
    let payload: Vec<f64> = out.trajectory.column("payload").expect("payload").collect();
    assert_eq!(
        (payload[299], payload[300], payload[699], payload[700]),
        (1.0, 6.0, 6.0, 1.0)
    );
}

#[test]
fn a_run_accounts_for_the_momentum_of_targets_and_released_masses() {
    run_with_events("shen2023", flexarm_model_shen2023::DOF);
    run_with_events("chain3", flexarm_model_chain3::DOF);
}

/// The adaptive integrator restarts at an event: the run after a capture at t_c is the run of a
/// fresh scenario started at t_c from the post-impact state, step for step. At 10 Hz and
/// rtol = 1e-6 every sample interval takes several steps, so a step size carried across the
/// event would give a different sequence (and final state, by about the tolerance).
#[test]
fn the_adaptive_integrator_restarts_at_an_event() {
    const N: usize = flexarm_model_shen2023::DOF;
    let tol = (1e-6, 1e-9);
    let rates: Vec<f64> = (0..N).map(|i| 0.3 * ((i % 3) as f64 - 1.0)).collect();
    let run = |sc: &Scenario| run_scenario(sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let capture_only =
        "[[events]]\nt = 0.3\nkind = \"capture\"\nmass = 5.0\nvelocity = [0.4, -0.3]\n";
    let whole = run(&scenario_at(
        "shen2023",
        &rates,
        capture_only,
        0.6,
        1.0,
        10.0,
        tol,
    ));
    let first = run(&scenario_at("shen2023", &rates, "", 0.3, 1.0, 10.0, tol));
    let last = first.trajectory.row(first.trajectory.rows() - 1);
    let zeta: [f64; N] = last[1..1 + N].try_into().expect("ζ");
    let mut v: [f64; N] = last[1 + N..1 + 2 * N].try_into().expect("ζ̇");
    capture::<Shen2023, N>(
        &mut PlantWorkspace::default(),
        &zeta,
        &mut v,
        1.0,
        5.0,
        [0.4, -0.3],
    )
    .expect("regular");
    let text = format!(
        "model = \"shen2023\"\nduration = 0.3\ncontrol_rate = 10.0\n[plant]\npayload = 6.0\n\
         [integrator]\nkind = \"dormand-prince\"\nrtol = 1e-6\natol = 1e-9\n\
         [initial]\nzeta = {:?}\nzeta_dot = {:?}\n",
        zeta.to_vec(),
        v.to_vec()
    );
    let second = run(&Scenario::from_str(&text, "second.toml").unwrap_or_else(|e| panic!("{e}")));
    assert!(
        first.summary.accepted_steps > 3 * 3,
        "several steps per interval: {}",
        first.summary.accepted_steps
    );
    let a = &whole.summary.final_zeta;
    let b = &second.summary.final_zeta;
    for i in 0..N {
        assert!((a[i] - b[i]).abs() < 1e-12, "ζ[{i}]: {} vs {}", a[i], b[i]);
    }
    assert_eq!(
        (whole.summary.accepted_steps, whole.summary.rejected_steps),
        (
            first.summary.accepted_steps + second.summary.accepted_steps,
            first.summary.rejected_steps + second.summary.rejected_steps
        )
    );
}
