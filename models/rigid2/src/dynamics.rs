//! The model's dynamics; see the crate documentation. Generated from models/rigid2.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 5;

/// Number of links.
pub const LINKS: usize = 2;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 0;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [0, 0];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [];

/// Base coordinates at the start of ζ: 3 (x0, y0, θ0) for a free-floating base, 0 for a fixed one.
pub const BASE_COORDINATES: usize = 3;

/// Index in ζ of θ1: ζ is ordered base, joints, then modes, so the joints are `ζ[JOINT_START..MODE_START]`.
pub const JOINT_START: usize = BASE_COORDINATES;

/// Index in ζ of the first modal coordinate: the modes, link by link, are `ζ[MODE_START..DOF]`.
pub const MODE_START: usize = BASE_COORDINATES + JOINTS;

const _: () = assert!(MODE_START + MODES == DOF);

/// Number of joint angles whose sine and cosine the functions take.
pub const ANGLES: usize = 3;

/// Coordinate names in ζ order: base, joints, then modes.
pub const COORDINATES: [&str; DOF] = ["x0", "y0", "theta0", "theta1", "theta2"];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [2, 3, 4];

/// True when the base is free-floating (ζ starts with x0, y0, θ0).
pub const FREE_FLOATING: bool = true;

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi βij⁴ li.
pub const STIFFNESS: [f64; DOF] = [0.0, 0.0, 0.0, 0.0, 0.0];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Sines and cosines of the joint angles theta0, theta1, theta2, the only transcendental inputs.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Trig {
    /// Sines, in [`ANGLE_INDICES`] order.
    pub sin: [f64; ANGLES],
    /// Cosines, in [`ANGLE_INDICES`] order.
    pub cos: [f64; ANGLES],
}

impl Trig {
    /// Evaluates the sines and cosines at ζ (angles within ±[`SIN_COS_MAX_ABS`]).
    pub fn new(zeta: &[f64; DOF]) -> Trig {
        let (s0, c0) = sin_cos(zeta[2]);
        let (s1, c1) = sin_cos(zeta[3]);
        let (s2, c2) = sin_cos(zeta[4]);
        Trig {
            sin: [s0, s1, s2],
            cos: [c0, c1, c2],
        }
    }
}

/// Largest |angle| (rad) for which [`sin_cos`] is accurate (its reduction is exact below 2²⁰·π/2).
pub const SIN_COS_MAX_ABS: f64 = 1.0e6;

/// `(sin x, cos x)` without std or libm: within 1 ulp of libm for |x| ≤ 100, 2 ulp for
/// |x| ≤ [`SIN_COS_MAX_ABS`] (absolutely within 1e-28 near zeros of sin and cos).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    const TWO_OVER_PI: f64 = 0.636_619_772_367_581_4;
    const ROUND: f64 = 6_755_399_441_055_744.0;
    const PIO2_1: f64 = 1.570_796_326_734_125_6;
    const PIO2_2: f64 = 6.077_100_506_303_966e-11;
    const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
    const S1: f64 = -1.666_666_666_666_663_2e-1;
    const S2: f64 = 8.333_333_333_322_49e-3;
    const S3: f64 = -1.984_126_982_985_795e-4;
    const S4: f64 = 2.755_731_370_707_006_8e-6;
    const S5: f64 = -2.505_076_025_340_686_3e-8;
    const S6: f64 = 1.589_690_995_211_55e-10;
    const C1: f64 = 4.166_666_666_666_66e-2;
    const C2: f64 = -1.388_888_888_887_411e-3;
    const C3: f64 = 2.480_158_728_947_673e-5;
    const C4: f64 = -2.755_731_435_139_066_3e-7;
    const C5: f64 = 2.087_572_321_298_175e-9;
    const C6: f64 = -1.135_964_755_778_819_5e-11;
    let n = (x * TWO_OVER_PI + ROUND) - ROUND;
    let y = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let z = y * y;
    let zz = z * z;
    let rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
    let v = z * y;
    let sin = y + v * (S1 + z * rs);
    let rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_hz = 1.0 - hz;
    let cos = one_hz + (((1.0 - one_hz) - hz) + z * rc);
    let quadrant = (n as i64) & 3;
    let (s, c) = if quadrant & 1 == 1 { (cos, -sin) } else { (sin, cos) };
    if quadrant & 2 == 2 { (-s, -c) } else { (s, c) }
}

/// Mass matrix split by payload mass: M(ζ; m) = M0(ζ) + m·Cm(ζ) (docs/model.md §2).
pub fn mass_matrix(
    zeta: &[f64; DOF],
    trig: &Trig,
    m0: &mut [[f64; DOF]; DOF],
    cm: &mut [[f64; DOF]; DOF],
) {
    let _ = zeta;
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t0 * c2 + (t1 * s2);
    let t3 = t2 * -3.75;
    let t4 = t1 * c2 - (t0 * s2);
    let t5 = t4 * 3.75;
    let t6 = c2 * 15.0;
    let t7 = c2 * 7.5;
    let t8 = 6.249999999999999 + t7;
    let t9 = t2 * -2.5;
    let t10 = t4 * 2.5;
    let t11 = c2 * 10.0;
    let t12 = c2 * 5.0;
    let t13 = 6.25 + t12;
    let t14 = t0 * -19.0 - (t2 * 3.75);
    let t15 = t5 + (t1 * 19.0);
    let t16 = c1 * c2 - (s1 * s2);
    let t17 = 7.5 * t16;
    let t18 = 6.249999999999999 + (t7 + t17);
    let t19 = t0 * -2.0 - (t2 * 2.5);
    let t20 = t10 + (t1 * 2.0);
    let t21 = 5.0 * t16;
    let t22 = 6.25 + (t12 + t21);
    let t23 = t14 - (s0 * 37.0);
    let t24 = t15 + (c0 * 37.0);
    let t25 = 38.916666666666664 + (t6 + (t17 + (c1 * 38.0)));
    let t26 = t19 - (s0 * 2.0);
    let t27 = t20 + (c0 * 2.0);
    let t28 = 10.25 + (t11 + (t21 + (c1 * 4.0)));
    m0[0][0] = 58.5;
    m0[0][1] = 0.0;
    m0[0][2] = t23;
    m0[0][3] = t14;
    m0[0][4] = t3;
    m0[1][0] = 0.0;
    m0[1][1] = 58.5;
    m0[1][2] = t24;
    m0[1][3] = t15;
    m0[1][4] = t5;
    m0[2][0] = t23;
    m0[2][1] = t24;
    m0[2][2] = 147.91666666666666 + (t6 + (c1 * 76.0 + (15.0 * t16)));
    m0[2][3] = t25;
    m0[2][4] = t18;
    m0[3][0] = t14;
    m0[3][1] = t15;
    m0[3][2] = t25;
    m0[3][3] = 38.916666666666664 + t6;
    m0[3][4] = t8;
    m0[4][0] = t3;
    m0[4][1] = t5;
    m0[4][2] = t18;
    m0[4][3] = t8;
    m0[4][4] = 6.249999999999999;
    cm[0][0] = 1.0;
    cm[0][1] = 0.0;
    cm[0][2] = t26;
    cm[0][3] = t19;
    cm[0][4] = t9;
    cm[1][0] = 0.0;
    cm[1][1] = 1.0;
    cm[1][2] = t27;
    cm[1][3] = t20;
    cm[1][4] = t10;
    cm[2][0] = t26;
    cm[2][1] = t27;
    cm[2][2] = 14.25 + (t11 + (c1 * 8.0 + (10.0 * t16)));
    cm[2][3] = t28;
    cm[2][4] = t22;
    cm[3][0] = t19;
    cm[3][1] = t20;
    cm[3][2] = t28;
    cm[3][3] = 10.25 + t11;
    cm[3][4] = t13;
    cm[4][0] = t9;
    cm[4][1] = t10;
    cm[4][2] = t22;
    cm[4][3] = t13;
    cm[4][4] = 6.25;
}

/// Christoffel Coriolis matrix split by payload mass: H = H0 + m·CH, so Ṁ − 2H is skew.
pub fn coriolis_matrix(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0: &mut [[f64; DOF]; DOF],
    ch: &mut [[f64; DOF]; DOF],
) {
    let _ = zeta;
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t1 * c2 - (t0 * s2);
    let theta0_dot = zeta_dot[2];
    let theta1_dot = zeta_dot[3];
    let theta2_dot = zeta_dot[4];
    let t3 = theta0_dot + theta1_dot;
    let t4 = theta2_dot + t3;
    let t5 = -(t2 * t4);
    let t6 = t0 * c2 + (t1 * s2);
    let t7 = -(t4 * t6);
    let t8 = s1 * c2 + (c1 * s2);
    let t9 = s2 * 7.5;
    let t10 = s2 * theta2_dot;
    let t11 = -(s2 * t4);
    let t12 = s2 * 5.0;
    let t13 = t2 * 3.75;
    let t14 = t1 * -19.0 - t13;
    let t15 = theta2_dot * t13;
    let t16 = 3.75 * t6;
    let t17 = t0 * -19.0 - t16;
    let t18 = theta2_dot * t16;
    let t19 = s1 * -38.0 - (t8 * 7.5);
    let t20 = (-t8) - s2;
    let t21 = theta2_dot * t20;
    let t22 = 7.5 * t21;
    let t23 = theta0_dot * (-t20);
    let t24 = t2 * 2.5;
    let t25 = t1 * -2.0 - t24;
    let t26 = theta2_dot * t24;
    let t27 = t6 * 2.5;
    let t28 = t0 * -2.0 - t27;
    let t29 = theta2_dot * t27;
    let t30 = s1 * -4.0 - (t8 * 5.0);
    let t31 = 5.0 * t21;
    h0[0][0] = 0.0;
    h0[0][1] = 0.0;
    h0[0][2] = theta0_dot * (t14 - (c0 * 37.0)) + (theta1_dot * t14) - t15;
    h0[0][3] = t3 * t14 - t15;
    h0[0][4] = t5 * 3.75;
    h0[1][0] = 0.0;
    h0[1][1] = 0.0;
    h0[1][2] = theta0_dot * (t17 - (s0 * 37.0)) + (theta1_dot * t17) - t18;
    h0[1][3] = t3 * t17 - t18;
    h0[1][4] = 3.75 * t7;
    h0[2][0] = 0.0;
    h0[2][1] = 0.0;
    h0[2][2] = theta1_dot * t19 + t22;
    h0[2][3] = t22 + (t3 * t19);
    h0[2][4] = t4 * (t8 * -7.5 - t9);
    h0[3][0] = 0.0;
    h0[3][1] = 0.0;
    h0[3][2] = theta0_dot * (-t19) - (theta2_dot * t9);
    h0[3][3] = -7.5 * t10;
    h0[3][4] = 7.5 * t11;
    h0[4][0] = 0.0;
    h0[4][1] = 0.0;
    h0[4][2] = theta1_dot * t9 + (7.5 * t23);
    h0[4][3] = t3 * t9;
    h0[4][4] = 0.0;
    ch[0][0] = 0.0;
    ch[0][1] = 0.0;
    ch[0][2] = theta1_dot * t25 + (theta0_dot * (t25 - (c0 * 2.0)) - t26);
    ch[0][3] = t3 * t25 - t26;
    ch[0][4] = t5 * 2.5;
    ch[1][0] = 0.0;
    ch[1][1] = 0.0;
    ch[1][2] = theta1_dot * t28 + (theta0_dot * (t28 - (s0 * 2.0)) - t29);
    ch[1][3] = t3 * t28 - t29;
    ch[1][4] = t7 * 2.5;
    ch[2][0] = 0.0;
    ch[2][1] = 0.0;
    ch[2][2] = theta1_dot * t30 + t31;
    ch[2][3] = t31 + (t3 * t30);
    ch[2][4] = t4 * (t8 * -5.0 - t12);
    ch[3][0] = 0.0;
    ch[3][1] = 0.0;
    ch[3][2] = theta0_dot * (-t30) - (theta2_dot * t12);
    ch[3][3] = t10 * -5.0;
    ch[3][4] = t11 * 5.0;
    ch[4][0] = 0.0;
    ch[4][1] = 0.0;
    ch[4][2] = theta1_dot * t12 + (5.0 * t23);
    ch[4][3] = t3 * t12;
    ch[4][4] = 0.0;
}

/// Coriolis and centrifugal forces split by payload mass: H·ζ̇ = h0v + m·chv, without forming H.
pub fn coriolis_forces(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0v: &mut [f64; DOF],
    chv: &mut [f64; DOF],
) {
    let _ = zeta;
    let theta2_dot = zeta_dot[4];
    let theta0_dot = zeta_dot[2];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t0 = s1 * c2 + (c1 * s2);
    let t1 = s2 + t0;
    let t2 = theta0_dot * t1;
    let t3 = theta2_dot * t1;
    let theta1_dot = zeta_dot[3];
    let t4 = s1 * 38.0 + (t0 * 7.5);
    let t5 = theta2_dot * s2;
    let t6 = 15.0 * theta1_dot;
    let t7 = theta2_dot * 7.5;
    let t8 = s2 * (theta1_dot * theta1_dot);
    let t9 = s1 * 4.0 + (t0 * 5.0);
    let t10 = theta1_dot * 10.0;
    let t11 = theta2_dot * 5.0;
    let t12 = theta2_dot * theta2_dot;
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let t13 = c1 * s0 + (s1 * c0);
    let t14 = c1 * c0 - (s1 * s0);
    let t15 = c2 * t14 - (s2 * t13);
    let t16 = t12 * t15;
    let t17 = t14 * 19.0 + (t15 * 3.75);
    let t18 = t7 * t15;
    let t19 = c2 * t13 + (s2 * t14);
    let t20 = t12 * t19;
    let t21 = t13 * 19.0 + (3.75 * t19);
    let t22 = t7 * t19;
    let t23 = t14 * 2.0 + (t15 * 2.5);
    let t24 = t11 * t15;
    let t25 = t13 * 2.0 + (t19 * 2.5);
    let t26 = t11 * t19;
    h0v[0] = t16 * -3.75 - (theta1_dot * (theta1_dot * t17 + t18))
        - (theta0_dot
            * (theta0_dot * (t17 + (c0 * 37.0))
                + (t18 + (theta1_dot * (38.0 * t14 + (7.5 * t15))))));
    h0v[1] = -3.75 * t20 - (theta1_dot * (theta1_dot * t21 + t22))
        - (theta0_dot
            * (theta0_dot * (t21 + (s0 * 37.0))
                + (t22 + (theta1_dot * (38.0 * t13 + (7.5 * t19))))));
    h0v[2] = (-(theta2_dot * (t2 * 15.0 + (t3 * 7.5))))
        - (theta1_dot
            * (theta0_dot * (s1 * 76.0 + (t0 * 15.0))
                + (theta1_dot * t4 + (t3 * 15.0))));
    h0v[3] = (-(t5 * (t6 + t7))) - (theta0_dot * (15.0 * t5 - (theta0_dot * t4)));
    h0v[4] = theta0_dot * (s2 * t6 + (t2 * 7.5)) + (7.5 * t8);
    chv[0] = t16 * -2.5 - (theta1_dot * (theta1_dot * t23 + t24))
        - (theta0_dot
            * (theta0_dot * (t23 + (c0 * 2.0))
                + (t24 + (theta1_dot * (4.0 * t14 + (5.0 * t15))))));
    chv[1] = t20 * -2.5 - (theta1_dot * (theta1_dot * t25 + t26))
        - (theta0_dot
            * (theta0_dot * (t25 + (s0 * 2.0))
                + (t26 + (theta1_dot * (4.0 * t13 + (5.0 * t19))))));
    chv[2] = (-(theta2_dot * (t2 * 10.0 + (t3 * 5.0))))
        - (theta1_dot
            * (theta0_dot * (s1 * 8.0 + (t0 * 10.0)) + (theta1_dot * t9 + (t3 * 10.0))));
    chv[3] = (-(t5 * (t10 + t11))) - (theta0_dot * (t5 * 10.0 - (theta0_dot * t9)));
    chv[4] = theta0_dot * (s2 * t10 + (t2 * 5.0)) + (t8 * 5.0);
}

/// Partial derivatives `dm0[k] = ∂M0/∂ζk`, `dcm[k] = ∂Cm/∂ζk`, for the joint-space model (docs/model.md §3).
pub fn mass_matrix_partials(
    zeta: &[f64; DOF],
    trig: &Trig,
    dm0: &mut [[[f64; DOF]; DOF]; DOF],
    dcm: &mut [[[f64; DOF]; DOF]; DOF],
) {
    let _ = zeta;
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t1 * c2 - (t0 * s2);
    let t3 = t2 * -3.75;
    let t4 = t0 * c2 + (t1 * s2);
    let t5 = -3.75 * t4;
    let t6 = s1 * c2 + (c1 * s2);
    let t7 = t6 * -7.5;
    let t8 = (-t6) - s2;
    let t9 = t8 * 7.5;
    let t10 = s2 * -7.5;
    let t11 = t2 * -2.5;
    let t12 = t4 * -2.5;
    let t13 = t6 * -5.0;
    let t14 = t8 * 5.0;
    let t15 = s2 * -5.0;
    let t16 = t1 * -19.0 - (t2 * 3.75);
    let t17 = t0 * -19.0 - (t4 * 3.75);
    let t18 = s1 * -38.0 - (t6 * 7.5);
    let t19 = t7 - (s2 * 15.0);
    let t20 = t1 * -2.0 - (t2 * 2.5);
    let t21 = t0 * -2.0 - (t4 * 2.5);
    let t22 = s1 * -4.0 - (t6 * 5.0);
    let t23 = t13 - (s2 * 10.0);
    let t24 = t16 - (c0 * 37.0);
    let t25 = t17 - (s0 * 37.0);
    let t26 = t20 - (c0 * 2.0);
    let t27 = t21 - (s0 * 2.0);
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[2][0][2] = t24;
    dm0[2][0][3] = t16;
    dm0[2][0][4] = t3;
    dm0[2][1][2] = t25;
    dm0[2][1][3] = t17;
    dm0[2][1][4] = t5;
    dm0[2][2][0] = t24;
    dm0[2][2][1] = t25;
    dm0[2][3][0] = t16;
    dm0[2][3][1] = t17;
    dm0[2][4][0] = t3;
    dm0[2][4][1] = t5;
    dm0[3][0][2] = t16;
    dm0[3][0][3] = t16;
    dm0[3][0][4] = t3;
    dm0[3][1][2] = t17;
    dm0[3][1][3] = t17;
    dm0[3][1][4] = t5;
    dm0[3][2][0] = t16;
    dm0[3][2][1] = t17;
    dm0[3][2][2] = s1 * -76.0 - (t6 * 15.0);
    dm0[3][2][3] = t18;
    dm0[3][2][4] = t7;
    dm0[3][3][0] = t16;
    dm0[3][3][1] = t17;
    dm0[3][3][2] = t18;
    dm0[3][4][0] = t3;
    dm0[3][4][1] = t5;
    dm0[3][4][2] = t7;
    dm0[4][0][2] = t3;
    dm0[4][0][3] = t3;
    dm0[4][0][4] = t3;
    dm0[4][1][2] = t5;
    dm0[4][1][3] = t5;
    dm0[4][1][4] = t5;
    dm0[4][2][0] = t3;
    dm0[4][2][1] = t5;
    dm0[4][2][2] = t8 * 15.0;
    dm0[4][2][3] = t19;
    dm0[4][2][4] = t9;
    dm0[4][3][0] = t3;
    dm0[4][3][1] = t5;
    dm0[4][3][2] = t19;
    dm0[4][3][3] = s2 * -15.0;
    dm0[4][3][4] = t10;
    dm0[4][4][0] = t3;
    dm0[4][4][1] = t5;
    dm0[4][4][2] = t9;
    dm0[4][4][3] = t10;
    dcm[2][0][2] = t26;
    dcm[2][0][3] = t20;
    dcm[2][0][4] = t11;
    dcm[2][1][2] = t27;
    dcm[2][1][3] = t21;
    dcm[2][1][4] = t12;
    dcm[2][2][0] = t26;
    dcm[2][2][1] = t27;
    dcm[2][3][0] = t20;
    dcm[2][3][1] = t21;
    dcm[2][4][0] = t11;
    dcm[2][4][1] = t12;
    dcm[3][0][2] = t20;
    dcm[3][0][3] = t20;
    dcm[3][0][4] = t11;
    dcm[3][1][2] = t21;
    dcm[3][1][3] = t21;
    dcm[3][1][4] = t12;
    dcm[3][2][0] = t20;
    dcm[3][2][1] = t21;
    dcm[3][2][2] = s1 * -8.0 - (t6 * 10.0);
    dcm[3][2][3] = t22;
    dcm[3][2][4] = t13;
    dcm[3][3][0] = t20;
    dcm[3][3][1] = t21;
    dcm[3][3][2] = t22;
    dcm[3][4][0] = t11;
    dcm[3][4][1] = t12;
    dcm[3][4][2] = t13;
    dcm[4][0][2] = t11;
    dcm[4][0][3] = t11;
    dcm[4][0][4] = t11;
    dcm[4][1][2] = t12;
    dcm[4][1][3] = t12;
    dcm[4][1][4] = t12;
    dcm[4][2][0] = t11;
    dcm[4][2][1] = t12;
    dcm[4][2][2] = t8 * 10.0;
    dcm[4][2][3] = t23;
    dcm[4][2][4] = t14;
    dcm[4][3][0] = t11;
    dcm[4][3][1] = t12;
    dcm[4][3][2] = t23;
    dcm[4][3][3] = s2 * -10.0;
    dcm[4][3][4] = t15;
    dcm[4][4][0] = t11;
    dcm[4][4][1] = t12;
    dcm[4][4][2] = t14;
    dcm[4][4][3] = t15;
}

/// Payload point r_p(ζ) in the inertial frame (m) (docs/model.md §2): the last link's end point `r0 + R(θ0)(l0, 0) + Σi R(αi)(li, Σj φij(li) qij)`, lengths in [`parameters`], tip values φij(li) in [`modal`] (zero on pinned-pinned links).
pub fn payload_position(zeta: &[f64; DOF], trig: &Trig) -> [f64; 2] {
    let x0 = zeta[0];
    let c0 = trig.cos[0];
    let s0 = trig.sin[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = c0 * c1 - (s0 * s1);
    let t1 = s0 * c1 + (c0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let y0 = zeta[1];
    [
        x0 + (c0 * 2.0) + (t0 * 2.0) + ((t0 * c2 - (t1 * s2)) * 2.5),
        y0 + (s0 * 2.0) + (t1 * 2.0) + (2.5 * (t1 * c2 + (t0 * s2))),
    ]
}

/// J_p = ∂r_p/∂ζ (2 × DOF, jp[axis][coordinate]); Cm = J_pᵀ J_p.
pub fn payload_jacobian(zeta: &[f64; DOF], trig: &Trig, jp: &mut [[f64; DOF]; 2]) {
    let _ = zeta;
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t0 * c2 + (t1 * s2);
    let t3 = (t1 * c2 - (t0 * s2)) * 2.5;
    let t4 = t0 * -2.0 - (t2 * 2.5);
    let t5 = t3 + (t1 * 2.0);
    jp[0][0] = 1.0;
    jp[0][1] = 0.0;
    jp[0][2] = t4 - (s0 * 2.0);
    jp[0][3] = t4;
    jp[0][4] = t2 * -2.5;
    jp[1][0] = 0.0;
    jp[1][1] = 1.0;
    jp[1][2] = t5 + (c0 * 2.0);
    jp[1][3] = t5;
    jp[1][4] = t3;
}

/// Mode shape φ of modal coordinate `mode` (0-based among the [`MODES`], ζ order: `ζ[MODE_START + mode]`) at `x` (m) from the root of its link [`MODE_LINK`], 0 ≤ x ≤ l ([`LINK_LENGTHS`]): the Euler–Bernoulli eigenfunction of the derivation, normalised to ∫₀ˡ φ² dx = l (docs/model.md §1.4), so the link deflects by u(x) = Σ φ(x) q over its modes. A `mode` ≥ [`MODES`] has no shape and gives 0.0. This model has no modes: always 0.0.
pub fn mode_shape(mode: usize, x: f64) -> f64 {
    let _ = (mode, x);
    0.0
}

/// Modal constants computed at generation time (∫φ² = l for every mode).
pub mod modal {}

/// Physical parameters of the model file.
pub mod parameters {
    /// Base mass m0 (kg).
    pub const BASE_MASS: f64 = 40.0;
    /// Base moment of inertia J0 (kg·m²).
    pub const BASE_INERTIA: f64 = 35.0;
    /// Base centre of mass to joint 1 (m).
    pub const JOINT_OFFSET: f64 = 2.0;
    /// Number of links.
    pub const LINKS: usize = 2;
    /// Link lengths l (m).
    pub const LENGTH: [f64; LINKS] = [2.0, 2.5];
    /// Linear densities ρ (kg/m).
    pub const DENSITY: [f64; LINKS] = [4.0, 1.2];
    /// Flexural rigidities EI (N·m²), 0 for rigid links.
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [0.0, 0.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [5.0, 2.5];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [0, 0];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = ["rigid", "rigid"];
}
