//! Using flexarm in one's own work: link a generated model crate by its package name, wire it
//! to the runtime with one macro line, and close a loop of your own around the runtime's plant.
//!
//! `cargo run -p flexarm --release --example own_controller`: a joint PD law slews the
//! three-link `chain3` arm (2 kg payload, 1 % modal damping) towards θ = (0.4, -0.3, 0.5) rad;
//! link 3 is left vibrating (a PD law does nothing for the modes). Its stiff modes want the
//! adaptive integrator: RK4 at two steps per 1 ms sample goes unstable.
//! For your arm: `cargo xtask regenerate --model my_arm.toml --out my_arm`, depend on
//! `flexarm-model-my_arm = { path = "my_arm" }` and change the macro line below.

use flexarm::catalog::{PlantOf, StateOf};
use flexarm::dynamics::plant::{Disturbance, PlantError, PlantWorkspace};
use flexarm::model::GeneratedModel;
use flexarm::numerics::integrator::{Integrator, Method};

flexarm::generated_model!(MyArm, flexarm_model_chain3, "chain3");

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let plant = PlantOf::<MyArm>::new(2.0, &[0.01; MyArm::MODES], Disturbance::None);
    let mut ws = PlantWorkspace::default();
    let mut integrator = Integrator::new(Method::DormandPrince {
        rtol: 1e-10,
        atol: 1e-12,
    });
    let mut y = StateOf::<MyArm>::zero();
    let joint = |i: usize| MyArm::BASE + i;
    let target = [0.4, -0.3, 0.5];
    let (kp, kd) = (40.0, 10.0);
    let rate = 1000.0;
    let mut tau = [0.0; MyArm::JOINTS];
    for k in 0..(20.0 * rate) as usize {
        let t = k as f64 / rate;
        // The controller: measured joint angles and rates in, torques out (held for 1 ms).
        for (i, tau) in tau.iter_mut().enumerate() {
            *tau = kp * (target[i] - y.zeta[joint(i)]) - kd * y.zeta_dot[joint(i)];
        }
        let mut f = |t: f64, s: &StateOf<MyArm>| {
            let a = plant.accelerations(&mut ws, t, &s.zeta, &s.zeta_dot, &tau)?;
            Ok::<_, PlantError>(StateOf::<MyArm> {
                zeta: s.zeta_dot,
                zeta_dot: std::array::from_fn(|i| a[i]),
            })
        };
        integrator.advance(&mut f, t, t + 1.0 / rate, &mut y)?;
    }
    let theta: Vec<String> = (0..MyArm::JOINTS)
        .map(|i| format!("{:.4}", y.zeta[joint(i)]))
        .collect();
    let [px, py, l0] = plant
        .momentum(&mut ws, &y.zeta, &y.zeta_dot)
        .expect("free-floating");
    println!(
        "{} after 20 s: θ = ({}) rad, momenta ({px:.1e}, {py:.1e}, {l0:.1e})",
        MyArm::NAME,
        theta.join(", ")
    );
    Ok(())
}
