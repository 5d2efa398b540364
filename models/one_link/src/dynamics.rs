//! The model's dynamics; see the crate documentation. Generated from models/one_link.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 6;

/// Number of links.
pub const LINKS: usize = 1;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 2;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [2];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [0, 0];

/// Base coordinates at the start of ζ: 3 (x0, y0, θ0) for a free-floating base, 0 for a fixed one.
pub const BASE_COORDINATES: usize = 3;

/// Index in ζ of θ1: ζ is ordered base, joints, then modes, so the joints are `ζ[JOINT_START..MODE_START]`.
pub const JOINT_START: usize = BASE_COORDINATES;

/// Index in ζ of the first modal coordinate: the modes, link by link, are `ζ[MODE_START..DOF]`.
pub const MODE_START: usize = BASE_COORDINATES + JOINTS;

const _: () = assert!(MODE_START + MODES == DOF);

/// Number of joint angles whose sine and cosine the functions take.
pub const ANGLES: usize = 2;

/// Coordinate names in ζ order: base, joints, then modes.
pub const COORDINATES: [&str; DOF] = ["x0", "y0", "theta0", "theta1", "q11", "q12"];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [2, 3];

/// True when the base is free-floating (ζ starts with x0, y0, θ0).
pub const FREE_FLOATING: bool = true;

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi βij⁴ li.
pub const STIFFNESS: [f64; DOF] = [
    0.0,
    0.0,
    0.0,
    0.0,
    219.77534877024328,
    8631.44566245993,
];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Sines and cosines of the joint angles theta0, theta1, the only transcendental inputs.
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
        Trig {
            sin: [s0, s1],
            cos: [c0, c1],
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
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = t0 * -2.3489752681188767;
    let t2 = t0 * -1.3018076853321574;
    let t3 = c0 * c1 - (s0 * s1);
    let t4 = t3 * 2.3489752681188767;
    let t5 = t3 * 1.3018076853321574;
    let t6 = 2.5597158466945977 + (c1 * 1.1744876340594383);
    let t7 = 0.40845054098874034 + (c1 * 0.6509038426660787);
    let t8 = t0 * -2.0;
    let t9 = t0 * 2.0;
    let t10 = t3 * 2.0;
    let t11 = t3 * -2.0;
    let t12 = c1 + 3.0;
    let t13 = (-c1) - 3.0;
    let q11 = zeta[4];
    let q12 = zeta[5];
    let t14 = 2.3489752681188767 * q11 + (1.3018076853321574 * q12);
    let t15 = t0 * -2.25 - (t3 * t14);
    let t16 = t3 * 2.25 - (t0 * t14);
    let t17 = q12 * q12;
    let t18 = 3.0 * (q11 * q11);
    let t19 = 3.0 * t17;
    let t20 = 2.25 + (t18 + t19);
    let t21 = q11 - q12;
    let t22 = t0 * -1.5 - (t10 * t21);
    let t23 = t3 * 1.5 - (t9 * t21);
    let t24 = q11 * (4.0 * q11 - (q12 * 8.0));
    let t25 = 4.0 * t17;
    let t26 = 2.25 + (t24 + t25);
    let t27 = t15 - (s0 * 2.0);
    let t28 = t16 + (c0 * 2.0);
    let t29 = t22 - (s0 * 0.5);
    let t30 = t23 + (c0 * 0.5);
    let t31 = t20 + (c1 * 1.125)
        - (s1 * (1.1744876340594383 * q11 + (0.6509038426660787 * q12)));
    let t32 = s1 * t21;
    let t33 = t26 + (c1 * 0.75) - t32;
    m0[0][0] = 24.0;
    m0[0][1] = 0.0;
    m0[0][2] = t27;
    m0[0][3] = t15;
    m0[0][4] = t1;
    m0[0][5] = t2;
    m0[1][0] = 0.0;
    m0[1][1] = 24.0;
    m0[1][2] = t28;
    m0[1][3] = t16;
    m0[1][4] = t4;
    m0[1][5] = t5;
    m0[2][0] = t27;
    m0[2][1] = t28;
    m0[2][2] = 11.25 + (t19 + (t18 + (c1 * 2.25)) - (s1 * t14));
    m0[2][3] = t31;
    m0[2][4] = t6;
    m0[2][5] = t7;
    m0[3][0] = t15;
    m0[3][1] = t16;
    m0[3][2] = t31;
    m0[3][3] = t20;
    m0[3][4] = 2.5597158466945977;
    m0[3][5] = 0.40845054098874034;
    m0[4][0] = t1;
    m0[4][1] = t4;
    m0[4][2] = t6;
    m0[4][3] = 2.5597158466945977;
    m0[4][4] = 3.0;
    m0[4][5] = 0.0;
    m0[5][0] = t2;
    m0[5][1] = t5;
    m0[5][2] = t7;
    m0[5][3] = 0.40845054098874034;
    m0[5][4] = 0.0;
    m0[5][5] = 3.0;
    cm[0][0] = 1.0;
    cm[0][1] = 0.0;
    cm[0][2] = t29;
    cm[0][3] = t22;
    cm[0][4] = t8;
    cm[0][5] = t9;
    cm[1][0] = 0.0;
    cm[1][1] = 1.0;
    cm[1][2] = t30;
    cm[1][3] = t23;
    cm[1][4] = t10;
    cm[1][5] = t11;
    cm[2][0] = t29;
    cm[2][1] = t30;
    cm[2][2] = 2.5 + (t24 + (t25 + (c1 * 1.5) - (2.0 * t32)));
    cm[2][3] = t33;
    cm[2][4] = t12;
    cm[2][5] = t13;
    cm[3][0] = t22;
    cm[3][1] = t23;
    cm[3][2] = t33;
    cm[3][3] = t26;
    cm[3][4] = 3.0;
    cm[3][5] = -3.0;
    cm[4][0] = t8;
    cm[4][1] = t10;
    cm[4][2] = t12;
    cm[4][3] = 3.0;
    cm[4][4] = 4.0;
    cm[4][5] = -4.0;
    cm[5][0] = t9;
    cm[5][1] = t11;
    cm[5][2] = t13;
    cm[5][3] = -3.0;
    cm[5][4] = -4.0;
    cm[5][5] = 4.0;
}

/// Christoffel Coriolis matrix split by payload mass: H = H0 + m·CH, so Ṁ − 2H is skew.
pub fn coriolis_matrix(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0: &mut [[f64; DOF]; DOF],
    ch: &mut [[f64; DOF]; DOF],
) {
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = c0 * c1 - (s0 * s1);
    let theta0_dot = zeta_dot[2];
    let theta1_dot = zeta_dot[3];
    let t1 = theta0_dot + theta1_dot;
    let t2 = t0 * t1;
    let t3 = -t2;
    let t4 = s0 * c1 + (c0 * s1);
    let t5 = t1 * t4;
    let t6 = -t5;
    let q11 = zeta[4];
    let t7 = q11 * 3.0;
    let t8 = t7 - (s1 * 1.1744876340594383);
    let q12 = zeta[5];
    let t9 = 3.0 * q12;
    let t10 = t9 - (s1 * 0.6509038426660787);
    let q11_dot = zeta_dot[4];
    let q12_dot = zeta_dot[5];
    let t11 = q11 * 4.0 - (q12 * 4.0);
    let t12 = t11 - s1;
    let t13 = -t12;
    let t14 = t1 * t11;
    let t15 = t1 * (-t11);
    let t16 = 2.3489752681188767 * q11_dot + (1.3018076853321574 * q12_dot);
    let t17 = t0 * t16;
    let t18 = t4 * q11;
    let t19 = t4 * q12;
    let t20 = t0 * 2.25;
    let t21 = t4 * t16;
    let t22 = t0 * q11;
    let t23 = t0 * q12;
    let t24 = t4 * -2.25;
    let t25 = q11_dot - q12_dot;
    let t26 = t0 * 1.5;
    let t27 = 2.0 * (t0 * t25);
    let t28 = t4 * 1.5;
    let t29 = 2.0 * (t4 * t25);
    let t30 = q11 - q12;
    let t31 = -t30;
    let t32 = 4.0 * (q11_dot * t30) + (4.0 * (q12_dot * t31));
    let t33 = 2.3489752681188767 * q11 + (1.3018076853321574 * q12);
    let t34 = t4 * t33;
    let t35 = t0 * t33;
    let t36 = q11 * 1.1744876340594383;
    let t37 = q12 * 0.6509038426660787;
    let t38 = s1 * -1.125;
    let t39 = t38 - (c1 * (t36 + t37));
    let t40 = t8 * q11_dot + (t10 * q12_dot);
    let t41 = 2.0 * (t4 * t30);
    let t42 = 2.0 * (t0 * t30);
    let t43 = s1 * -0.75 - (c1 * t30);
    let t44 = q11_dot * t12 + (q12_dot * t13);
    h0[0][0] = 0.0;
    h0[0][1] = 0.0;
    h0[0][2] = theta0_dot * (t34 - (c0 * 2.0) - t20) + (theta1_dot * (t34 - t20)) - t17;
    h0[0][3] = t1 * (2.3489752681188767 * t18 - t20 + (1.3018076853321574 * t19)) - t17;
    h0[0][4] = t3 * 2.3489752681188767;
    h0[0][5] = t3 * 1.3018076853321574;
    h0[1][0] = 0.0;
    h0[1][1] = 0.0;
    h0[1][2] = theta0_dot * (s0 * -2.0 - (t4 * 2.25) - t35) + (theta1_dot * (t24 - t35))
        - t21;
    h0[1][3] = t1 * (t24 - (2.3489752681188767 * t22) - (1.3018076853321574 * t23))
        - t21;
    h0[1][4] = 2.3489752681188767 * t6;
    h0[1][5] = 1.3018076853321574 * t6;
    h0[2][0] = 0.0;
    h0[2][1] = 0.0;
    h0[2][2] = theta1_dot * t39 + t40;
    h0[2][3] = t40 + (t1 * (t38 - (c1 * t36) - (c1 * t37)));
    h0[2][4] = t1 * t8;
    h0[2][5] = t1 * t10;
    h0[3][0] = 0.0;
    h0[3][1] = 0.0;
    h0[3][2] = theta0_dot * (-t39) + (t7 * q11_dot + (t9 * q12_dot));
    h0[3][3] = 3.0 * (q11 * q11_dot + (q12 * q12_dot));
    h0[3][4] = t1 * t7;
    h0[3][5] = t1 * t9;
    h0[4][0] = 0.0;
    h0[4][1] = 0.0;
    h0[4][2] = theta0_dot * (-t8) - (theta1_dot * t7);
    h0[4][3] = 3.0 * (-(t1 * q11));
    h0[4][4] = 0.0;
    h0[4][5] = 0.0;
    h0[5][0] = 0.0;
    h0[5][1] = 0.0;
    h0[5][2] = theta0_dot * (-t10) - (theta1_dot * t9);
    h0[5][3] = 3.0 * (-(t1 * q12));
    h0[5][4] = 0.0;
    h0[5][5] = 0.0;
    ch[0][0] = 0.0;
    ch[0][1] = 0.0;
    ch[0][2] = theta0_dot * (t41 - (c0 * 0.5) - t26) + (theta1_dot * (t41 - t26)) - t27;
    ch[0][3] = t1 * (2.0 * t18 - t26 - (2.0 * t19)) - t27;
    ch[0][4] = t3 * 2.0;
    ch[0][5] = t2 * 2.0;
    ch[1][0] = 0.0;
    ch[1][1] = 0.0;
    ch[1][2] = theta0_dot * (s0 * -0.5 - t28 - t42) + (theta1_dot * (t4 * -1.5 - t42))
        - t29;
    ch[1][3] = t1 * (2.0 * t23 - t28 - (2.0 * t22)) - t29;
    ch[1][4] = t6 * 2.0;
    ch[1][5] = t5 * 2.0;
    ch[2][0] = 0.0;
    ch[2][1] = 0.0;
    ch[2][2] = theta1_dot * t43 + t44;
    ch[2][3] = t44 + (t1 * (c1 * q12 - (s1 * 0.75) - (c1 * q11)));
    ch[2][4] = t1 * t12;
    ch[2][5] = t1 * t13;
    ch[3][0] = 0.0;
    ch[3][1] = 0.0;
    ch[3][2] = t32 + (theta0_dot * (-t43));
    ch[3][3] = t32;
    ch[3][4] = t14;
    ch[3][5] = t15;
    ch[4][0] = 0.0;
    ch[4][1] = 0.0;
    ch[4][2] = theta0_dot * t13 + (4.0 * (theta1_dot * t31));
    ch[4][3] = t15;
    ch[4][4] = 0.0;
    ch[4][5] = 0.0;
    ch[5][0] = 0.0;
    ch[5][1] = 0.0;
    ch[5][2] = theta0_dot * t12 + (4.0 * (theta1_dot * t30));
    ch[5][3] = t14;
    ch[5][4] = 0.0;
    ch[5][5] = 0.0;
}

/// Coriolis and centrifugal forces split by payload mass: H·ζ̇ = h0v + m·chv, without forming H.
pub fn coriolis_forces(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0v: &mut [f64; DOF],
    chv: &mut [f64; DOF],
) {
    let theta1_dot = zeta_dot[3];
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = c0 * c1 - (s0 * s1);
    let q11_dot = zeta_dot[4];
    let q12_dot = zeta_dot[5];
    let t1 = q11_dot * 4.697950536237753 + (q12_dot * 2.603615370664315);
    let t2 = t0 * t1;
    let t3 = s0 * c1 + (c0 * s1);
    let q11 = zeta[4];
    let q12 = zeta[5];
    let t4 = q11 * 2.3489752681188767 + (q12 * 1.3018076853321574);
    let t5 = t0 * 2.25 - (t3 * t4);
    let theta0_dot = zeta_dot[2];
    let t6 = 4.697950536237753 * q11 + (2.603615370664315 * q12);
    let t7 = t1 * t3;
    let t8 = t0 * t4 + (t3 * 2.25);
    let t9 = q12 * 6.0;
    let t10 = q11 * 6.0;
    let t11 = q12_dot * (t9 - (s1 * 1.3018076853321574))
        + (q11_dot * (t10 - (s1 * 2.3489752681188767)));
    let t12 = c1 * (q11 * 1.1744876340594383 + (q12 * 0.6509038426660787))
        + (s1 * 1.125);
    let t13 = 6.0 * (q11_dot * q11 + (q12_dot * q12));
    let t14 = theta1_dot * theta1_dot;
    let t15 = q11 * 3.0;
    let t16 = q12 * 3.0;
    let t17 = q11_dot - q12_dot;
    let t18 = q11 - q12;
    let t19 = t3 * t18;
    let t20 = t0 * 1.5 - (2.0 * t19);
    let t21 = t0 * t17 * 4.0;
    let t22 = t0 * t18;
    let t23 = t3 * 1.5 + (2.0 * t22);
    let t24 = 4.0 * (t3 * t17);
    let t25 = q12 * 8.0 - (q11 * 8.0) + (s1 * 2.0);
    let t26 = q12_dot * t25 + (q11_dot * (-t25));
    let t27 = c1 * t18;
    let t28 = t27 + (s1 * 0.75);
    let t29 = 8.0 * (q11_dot * t18 + (q12_dot * (-t18)));
    let t30 = t14 * t18;
    let t31 = theta0_dot
        * (theta0_dot * (s1 + (q12 * 4.0 - (q11 * 4.0)))
            + (8.0 * (-(theta1_dot * t18))));
    h0v[0] = (-(theta1_dot * (t2 + (theta1_dot * t5))))
        - (theta0_dot
            * (theta0_dot * (t5 + (c0 * 2.0))
                + (t2 + (theta1_dot * (t0 * 4.5 - (t3 * t6))))));
    h0v[1] = (-(theta1_dot * (t7 + (theta1_dot * t8))))
        - (theta0_dot
            * (theta0_dot * (t8 + (s0 * 2.0))
                + (t7 + (theta1_dot * (t0 * t6 + (t3 * 4.5))))));
    h0v[2] = theta0_dot * t11
        - (theta1_dot
            * (theta0_dot * (c1 * t4 + (s1 * 2.25)) + (theta1_dot * t12 - t11)));
    h0v[3] = theta0_dot * (theta0_dot * t12 + t13) + (theta1_dot * t13);
    h0v[4] = theta0_dot
        * (theta0_dot * (s1 * 1.1744876340594383 - t15) - (theta1_dot * t10))
        - (t14 * t15);
    h0v[5] = theta0_dot
        * (theta0_dot * (s1 * 0.6509038426660787 - t16) - (theta1_dot * t9))
        - (t14 * t16);
    chv[0] = (-(theta1_dot * (theta1_dot * t20 + t21)))
        - (theta0_dot
            * (theta0_dot * (t20 + (c0 * 0.5))
                + (t21 + (theta1_dot * (t0 * 3.0 - (t19 * 4.0))))));
    chv[1] = (-(theta1_dot * (theta1_dot * t23 + t24)))
        - (theta0_dot
            * (theta0_dot * (t23 + (s0 * 0.5))
                + (t24 + (theta1_dot * (t3 * 3.0 + (4.0 * t22))))));
    chv[2] = theta0_dot * t26
        - (theta1_dot
            * (theta0_dot * (s1 * 1.5 + (2.0 * t27)) + (theta1_dot * t28 - t26)));
    chv[3] = theta0_dot * (theta0_dot * t28 + t29) + (theta1_dot * t29);
    chv[4] = t31 + (4.0 * (-t30));
    chv[5] = 4.0 * t30 - t31;
}

/// Partial derivatives `dm0[k] = ∂M0/∂ζk`, `dcm[k] = ∂Cm/∂ζk`, for the joint-space model (docs/model.md §3).
pub fn mass_matrix_partials(
    zeta: &[f64; DOF],
    trig: &Trig,
    dm0: &mut [[[f64; DOF]; DOF]; DOF],
    dcm: &mut [[[f64; DOF]; DOF]; DOF],
) {
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = c0 * c1 - (s0 * s1);
    let t1 = t0 * -2.3489752681188767;
    let t2 = t0 * -1.3018076853321574;
    let t3 = s0 * c1 + (c0 * s1);
    let t4 = -2.3489752681188767 * t3;
    let t5 = -1.3018076853321574 * t3;
    let t6 = s1 * -1.1744876340594383;
    let t7 = s1 * -0.6509038426660787;
    let q11 = zeta[4];
    let t8 = q11 * 6.0;
    let q12 = zeta[5];
    let t9 = 6.0 * q12;
    let t10 = t0 * -2.0;
    let t11 = t0 * 2.0;
    let t12 = t3 * -2.0;
    let t13 = t3 * 2.0;
    let t14 = -s1;
    let t15 = q11 - q12;
    let t16 = q11 * 2.3489752681188767 + (q12 * 1.3018076853321574);
    let t17 = t3 * t16 - (t0 * 2.25);
    let t18 = t3 * -2.25 - (t0 * t16);
    let t19 = s1 * -1.125
        - (c1 * (q11 * 1.1744876340594383 + (q12 * 0.6509038426660787)));
    let t20 = t8 - (s1 * 1.1744876340594383);
    let t21 = t9 - (s1 * 0.6509038426660787);
    let t22 = t13 * t15 - (t0 * 1.5);
    let t23 = t3 * -1.5 - (t11 * t15);
    let t24 = c1 * t15;
    let t25 = s1 * -0.75 - t24;
    let t26 = t17 - (c0 * 2.0);
    let t27 = t18 - (s0 * 2.0);
    let t28 = t22 - (c0 * 0.5);
    let t29 = t23 - (s0 * 0.5);
    let t30 = q11 * 8.0 - (q12 * 8.0);
    let t31 = t30 - (s1 * 2.0);
    let t32 = t30 - s1;
    let t33 = -t32;
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[2][0][2] = t26;
    dm0[2][0][3] = t17;
    dm0[2][0][4] = t1;
    dm0[2][0][5] = t2;
    dm0[2][1][2] = t27;
    dm0[2][1][3] = t18;
    dm0[2][1][4] = t4;
    dm0[2][1][5] = t5;
    dm0[2][2][0] = t26;
    dm0[2][2][1] = t27;
    dm0[2][3][0] = t17;
    dm0[2][3][1] = t18;
    dm0[2][4][0] = t1;
    dm0[2][4][1] = t4;
    dm0[2][5][0] = t2;
    dm0[2][5][1] = t5;
    dm0[3][0][2] = t17;
    dm0[3][0][3] = t17;
    dm0[3][0][4] = t1;
    dm0[3][0][5] = t2;
    dm0[3][1][2] = t18;
    dm0[3][1][3] = t18;
    dm0[3][1][4] = t4;
    dm0[3][1][5] = t5;
    dm0[3][2][0] = t17;
    dm0[3][2][1] = t18;
    dm0[3][2][2] = s1 * -2.25 - (c1 * t16);
    dm0[3][2][3] = t19;
    dm0[3][2][4] = t6;
    dm0[3][2][5] = t7;
    dm0[3][3][0] = t17;
    dm0[3][3][1] = t18;
    dm0[3][3][2] = t19;
    dm0[3][4][0] = t1;
    dm0[3][4][1] = t4;
    dm0[3][4][2] = t6;
    dm0[3][5][0] = t2;
    dm0[3][5][1] = t5;
    dm0[3][5][2] = t7;
    dm0[4][0][2] = t1;
    dm0[4][0][3] = t1;
    dm0[4][1][2] = t4;
    dm0[4][1][3] = t4;
    dm0[4][2][0] = t1;
    dm0[4][2][1] = t4;
    dm0[4][2][2] = t8 - (s1 * 2.3489752681188767);
    dm0[4][2][3] = t20;
    dm0[4][3][0] = t1;
    dm0[4][3][1] = t4;
    dm0[4][3][2] = t20;
    dm0[4][3][3] = t8;
    dm0[5][0][2] = t2;
    dm0[5][0][3] = t2;
    dm0[5][1][2] = t5;
    dm0[5][1][3] = t5;
    dm0[5][2][0] = t2;
    dm0[5][2][1] = t5;
    dm0[5][2][2] = t9 - (s1 * 1.3018076853321574);
    dm0[5][2][3] = t21;
    dm0[5][3][0] = t2;
    dm0[5][3][1] = t5;
    dm0[5][3][2] = t21;
    dm0[5][3][3] = t9;
    dcm[2][0][2] = t28;
    dcm[2][0][3] = t22;
    dcm[2][0][4] = t10;
    dcm[2][0][5] = t11;
    dcm[2][1][2] = t29;
    dcm[2][1][3] = t23;
    dcm[2][1][4] = t12;
    dcm[2][1][5] = t13;
    dcm[2][2][0] = t28;
    dcm[2][2][1] = t29;
    dcm[2][3][0] = t22;
    dcm[2][3][1] = t23;
    dcm[2][4][0] = t10;
    dcm[2][4][1] = t12;
    dcm[2][5][0] = t11;
    dcm[2][5][1] = t13;
    dcm[3][0][2] = t22;
    dcm[3][0][3] = t22;
    dcm[3][0][4] = t10;
    dcm[3][0][5] = t11;
    dcm[3][1][2] = t23;
    dcm[3][1][3] = t23;
    dcm[3][1][4] = t12;
    dcm[3][1][5] = t13;
    dcm[3][2][0] = t22;
    dcm[3][2][1] = t23;
    dcm[3][2][2] = s1 * -1.5 - (2.0 * t24);
    dcm[3][2][3] = t25;
    dcm[3][2][4] = t14;
    dcm[3][2][5] = s1;
    dcm[3][3][0] = t22;
    dcm[3][3][1] = t23;
    dcm[3][3][2] = t25;
    dcm[3][4][0] = t10;
    dcm[3][4][1] = t12;
    dcm[3][4][2] = t14;
    dcm[3][5][0] = t11;
    dcm[3][5][1] = t13;
    dcm[3][5][2] = s1;
    dcm[4][0][2] = t10;
    dcm[4][0][3] = t10;
    dcm[4][1][2] = t12;
    dcm[4][1][3] = t12;
    dcm[4][2][0] = t10;
    dcm[4][2][1] = t12;
    dcm[4][2][2] = t31;
    dcm[4][2][3] = t32;
    dcm[4][3][0] = t10;
    dcm[4][3][1] = t12;
    dcm[4][3][2] = t32;
    dcm[4][3][3] = t15 * 8.0;
    dcm[5][0][2] = t11;
    dcm[5][0][3] = t11;
    dcm[5][1][2] = t13;
    dcm[5][1][3] = t13;
    dcm[5][2][0] = t11;
    dcm[5][2][1] = t13;
    dcm[5][2][2] = -t31;
    dcm[5][2][3] = t33;
    dcm[5][3][0] = t11;
    dcm[5][3][1] = t13;
    dcm[5][3][2] = t33;
    dcm[5][3][3] = 8.0 * (-t15);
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
    let q11 = zeta[4];
    let q12 = zeta[5];
    let t2 = q11 - q12;
    let y0 = zeta[1];
    [
        x0 + (c0 * 0.5) + (t0 * 1.5) - (t1 * t2 * 2.0),
        y0 + (s0 * 0.5) + (t1 * 1.5) + (2.0 * (t0 * t2)),
    ]
}

/// J_p = ∂r_p/∂ζ (2 × DOF, jp[axis][coordinate]); Cm = J_pᵀ J_p.
pub fn payload_jacobian(zeta: &[f64; DOF], trig: &Trig, jp: &mut [[f64; DOF]; 2]) {
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = t0 * 2.0;
    let t2 = c0 * c1 - (s0 * s1);
    let t3 = 2.0 * t2;
    let q11 = zeta[4];
    let q12 = zeta[5];
    let t4 = q11 - q12;
    let t5 = t0 * -1.5 - (t3 * t4);
    let t6 = t2 * 1.5 - (t1 * t4);
    jp[0][0] = 1.0;
    jp[0][1] = 0.0;
    jp[0][2] = t5 - (s0 * 0.5);
    jp[0][3] = t5;
    jp[0][4] = t0 * -2.0;
    jp[0][5] = t1;
    jp[1][0] = 0.0;
    jp[1][1] = 1.0;
    jp[1][2] = t6 + (c0 * 0.5);
    jp[1][3] = t6;
    jp[1][4] = t3;
    jp[1][5] = -2.0 * t2;
}

/// Mode shape φ of modal coordinate `mode` (0-based among the [`MODES`], ζ order: `ζ[MODE_START + mode]`) at `x` (m) from the root of its link [`MODE_LINK`], 0 ≤ x ≤ l ([`LINK_LENGTHS`]): the Euler–Bernoulli eigenfunction of the derivation, normalised to ∫₀ˡ φ² dx = l (docs/model.md §1.4), so the link deflects by u(x) = Σ φ(x) q over its modes. A `mode` ≥ [`MODES`] has no shape and gives 0.0.
pub fn mode_shape(mode: usize, x: f64) -> f64 {
    match mode {
        0 => {
            clamped_free(
                modal::LINK1_MODE1_BETA,
                modal::LINK1_MODE1_SIGMA,
                modal::LINK1_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        1 => {
            clamped_free(
                modal::LINK1_MODE2_BETA,
                modal::LINK1_MODE2_SIGMA,
                modal::LINK1_MODE2_ONE_MINUS_SIGMA,
                x,
            )
        }
        _ => 0.0,
    }
}

/// φ(x) = cosh βx − cos βx − σ(sinh βx − sin βx) of a clamped-free link, evaluated as
/// ½(1 − σ)e^{βx} + ½(1 + σ)e^{−βx} − cos βx + σ sin βx: cosh βx − σ sinh βx
/// without the cancellation of its two large terms.
#[inline]
fn clamped_free(beta: f64, sigma: f64, one_minus_sigma: f64, x: f64) -> f64 {
    let bx = beta * x;
    let (s, c) = sin_cos(bx);
    let e = exp(bx);
    let growing = 0.5 * one_minus_sigma * e;
    let decaying = 0.5 * (1.0 + sigma) / e;
    growing + decaying - c + sigma * s
}

/// Largest |x| for which [`exp`] is accurate (beyond it 2^k leaves the normal numbers).
pub const EXP_MAX_ABS: f64 = 700.0;

/// `e^x` without std or libm, within 1 ulp of libm for |x| ≤ [`EXP_MAX_ABS`].
#[inline]
pub fn exp(x: f64) -> f64 {
    const INV_LN2: f64 = 1.442_695_040_888_963_4;
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    const ROUND: f64 = 6_755_399_441_055_744.0;
    const P1: f64 = 1.666_666_666_666_660_2e-1;
    const P2: f64 = -2.777_777_777_701_559_3e-3;
    const P3: f64 = 6.613_756_321_437_934e-5;
    const P4: f64 = -1.653_390_220_546_525_2e-6;
    const P5: f64 = 4.138_136_797_057_238_5e-8;
    let k = (x * INV_LN2 + ROUND) - ROUND;
    let hi = x - k * LN2_HI;
    let lo = k * LN2_LO;
    let r = hi - lo;
    let z = r * r;
    let c = r - z * (P1 + z * (P2 + z * (P3 + z * (P4 + z * P5))));
    let y = 1.0 - ((lo - r * c / (2.0 - c)) - hi);
    let scale = f64::from_bits(((k as i64 + 1023) as u64) << 52);
    y * scale
}

/// Modal constants computed at generation time (∫φ² = l for every mode).
pub mod modal {
    /// Link 1, mode 1: wavenumber β (1/m).
    pub const LINK1_MODE1_BETA: f64 = 1.2500693791413073;
    /// Link 1, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 1, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 1, mode 1: tip deflection φ(l).
    pub const LINK1_MODE1_TIP: f64 = 2.0;
    /// Link 1, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE1_INTEGRAL: f64 = 1.1744876340594383;
    /// Link 1, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE1_FIRST_MOMENT: f64 = 1.2798579233472989;
    /// Link 1, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK1_MODE1_STIFFNESS: f64 = 219.77534877024328;
    /// Link 1, mode 2: wavenumber β (1/m).
    pub const LINK1_MODE2_BETA: f64 = 3.12939408864945;
    /// Link 1, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE2_SIGMA: f64 = 1.0184673187592195;
    /// Link 1, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE2_ONE_MINUS_SIGMA: f64 = -0.018467318759219403;
    /// Link 1, mode 2: tip deflection φ(l).
    pub const LINK1_MODE2_TIP: f64 = -2.0;
    /// Link 1, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE2_INTEGRAL: f64 = 0.6509038426660787;
    /// Link 1, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE2_FIRST_MOMENT: f64 = 0.20422527049437017;
    /// Link 1, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK1_MODE2_STIFFNESS: f64 = 8631.44566245993;
}

/// Physical parameters of the model file.
pub mod parameters {
    /// Base mass m0 (kg).
    pub const BASE_MASS: f64 = 20.0;
    /// Base moment of inertia J0 (kg·m²).
    pub const BASE_INERTIA: f64 = 8.0;
    /// Base centre of mass to joint 1 (m).
    pub const JOINT_OFFSET: f64 = 0.5;
    /// Number of links.
    pub const LINKS: usize = 1;
    /// Link lengths l (m).
    pub const LENGTH: [f64; LINKS] = [1.5];
    /// Linear densities ρ (kg/m).
    pub const DENSITY: [f64; LINKS] = [2.0];
    /// Flexural rigidities EI (N·m²), 0 for rigid links.
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [60.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [1.0];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [2];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = ["clamped-free"];
}
