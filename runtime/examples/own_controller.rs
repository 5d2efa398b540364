//! Using flexarm in one's own work: link a generated model crate, wire it to the runtime with
//! one macro line, and close a loop of your own around the runtime's plant.
//!
//! `cargo run -p flexarm --release --example own_controller`: a joint PD law slews the
//! paper's arm (6 kg payload, 1 % modal damping) to θ = (0.5, 0.5) rad within 15 s.

use flexarm::integrator::{Integrator, Method, State};
use flexarm::plant::{Disturbance, Plant, PlantWorkspace};

// Your own generated crate (`cargo xtask regenerate --model my_arm.toml --out my_arm`) goes
// here; the paper's model stands in for it.
flexarm::generated_model!(MyArm, flexarm_model_shen2023, "my_arm");

const N: usize = flexarm_model_shen2023::DOF;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let plant = Plant::<MyArm, N>::new(6.0, &[0.01; 4], Disturbance::None);
    let mut ws = PlantWorkspace::default();
    let mut integrator = Integrator::<N>::new(Method::Rk4 { substeps: 2 });
    let mut y = State::<N>::zero();
    let target = [0.5, 0.5];
    let (kp, kd) = ([40.0, 10.0], [80.0, 12.0]);
    let rate = 1000.0;
    for k in 0..(15.0 * rate) as usize {
        let t = k as f64 / rate;
        // The controller: measured joint angles and rates in, torques out (held for 1 ms).
        let tau: [f64; 2] = std::array::from_fn(|i| {
            kp[i] * (target[i] - y.zeta[3 + i]) - kd[i] * y.zeta_dot[3 + i]
        });
        let mut f = |t: f64, s: &State<N>| {
            let a = plant.accelerations(&mut ws, t, &s.zeta, &s.zeta_dot, &tau)?;
            Ok(State {
                zeta: s.zeta_dot,
                zeta_dot: std::array::from_fn(|i| a[i]),
            })
        };
        integrator.advance(&mut f, t, t + 1.0 / rate, &mut y)?;
    }
    let [px, py, l0] = plant.momentum(&mut ws, &y.zeta, &y.zeta_dot);
    println!(
        "after 15 s: θ = ({:.4}, {:.4}) rad, q21 = {:.2e} m, momenta ({px:.1e}, {py:.1e}, {l0:.1e})",
        y.zeta[3], y.zeta[4], y.zeta[7]
    );
    Ok(())
}
