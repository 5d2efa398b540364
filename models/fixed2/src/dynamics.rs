//! The model's dynamics; see the crate documentation. Generated from models/fixed2.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 5;

/// Number of links.
pub const LINKS: usize = 2;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 3;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [1, 2];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [0, 1, 1];

/// Base coordinates at the start of ζ: 3 (x0, y0, θ0) for a free-floating base, 0 for a fixed one.
pub const BASE_COORDINATES: usize = 0;

/// Index in ζ of θ1: ζ is ordered base, joints, then modes, so the joints are `ζ[JOINT_START..MODE_START]`.
pub const JOINT_START: usize = BASE_COORDINATES;

/// Index in ζ of the first modal coordinate: the modes, link by link, are `ζ[MODE_START..DOF]`.
pub const MODE_START: usize = BASE_COORDINATES + JOINTS;

const _: () = assert!(MODE_START + MODES == DOF);

/// Number of joint angles whose sine and cosine the functions take.
pub const ANGLES: usize = 2;

/// Coordinate names in ζ order: base, joints, then modes.
pub const COORDINATES: [&str; DOF] = ["theta1", "theta2", "q11", "q21", "q22"];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [0, 1];

/// True when the base is free-floating (ζ starts with x0, y0, θ0).
pub const FREE_FLOATING: bool = false;

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi βij⁴ li.
pub const STIFFNESS: [f64; DOF] = [
    0.0,
    0.0,
    286.16581871125436,
    370.87090104978563,
    14565.564555401135,
];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Sines and cosines of the joint angles theta1, theta2, the only transcendental inputs.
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
        let (s0, c0) = sin_cos(zeta[0]);
        let (s1, c1) = sin_cos(zeta[1]);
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
    let c2 = trig.cos[1];
    let t0 = c2 * 2.348975268118877;
    let t1 = c2 * 1.3018076853321572;
    let t2 = c2 * 4.0;
    let t3 = c2 * -4.0;
    let s2 = trig.sin[1];
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t4 = 2.348975268118877 * q21 + (1.3018076853321572 * q22);
    let t5 = c2 * 1.5 - (s2 * t4);
    let t6 = 7.638218141884542 + t5;
    let q11 = zeta[2];
    let t7 = s2 * q11;
    let t8 = 0.853238615564866 + (c2 * 1.4093851608713261 + (2.348975268118877 * t7));
    let t9 = 0.1361501803295802 + (c2 * 0.7810846111992943 + (1.3018076853321572 * t7));
    let t10 = q22 * q22;
    let t11 = 1.5 * (q21 * q21);
    let t12 = 1.5 * t10;
    let t13 = 0.5 + (t11 + t12);
    let t14 = q21 - q22;
    let t15 = c2 * 2.0 - (4.0 * (s2 * t14));
    let t16 = 2.4 + t15;
    let t17 = 2.0 + (c2 * 2.4 + (4.0 * t7));
    let t18 = -t17;
    let t19 = q21 * (4.0 * q21 - (q22 * 8.0));
    let t20 = 4.0 * t10;
    let t21 = 1.0 + (t19 + t20);
    let t22 = c2 * (t4 * q11 + 0.8999999999999999)
        + (t13
            + (s2
                * (1.5 * q11 - (q21 * 1.4093851608713261)
                    - (q22 * 0.7810846111992943))));
    let t23 = q11 * t14;
    let t24 = c2 * (1.2 + (4.0 * t23))
        + (t21 + (s2 * (2.0 * q11 - (q21 * 2.4) + (q22 * 2.4))));
    let t25 = 4.0 * q11;
    m0[0][0] = 5.252
        + (c2
            * (q11 * (q21 * 4.697950536237754 + (q22 * 2.6036153706643144))
                + 1.7999999999999998)
            + (s2 * (q11 * 3.0 - (q21 * 2.8187703217426523) - (q22 * 1.5621692223985886))
                + (t12 + (t11 + (12.4 * (q11 * q11))))));
    m0[0][1] = t22;
    m0[0][2] = t6;
    m0[0][3] = t8;
    m0[0][4] = t9;
    m0[1][0] = t22;
    m0[1][1] = t13;
    m0[1][2] = t5;
    m0[1][3] = 0.853238615564866;
    m0[1][4] = 0.1361501803295802;
    m0[2][0] = t6;
    m0[2][1] = t5;
    m0[2][2] = 12.4;
    m0[2][3] = t0;
    m0[2][4] = t1;
    m0[3][0] = t8;
    m0[3][1] = 0.853238615564866;
    m0[3][2] = t0;
    m0[3][3] = 1.5;
    m0[3][4] = 0.0;
    m0[4][0] = t9;
    m0[4][1] = 0.1361501803295802;
    m0[4][2] = t1;
    m0[4][3] = 0.0;
    m0[4][4] = 1.5;
    cm[0][0] = 2.44
        + (c2 * (2.4 + (8.0 * t23))
            + (s2 * (t25 - (q21 * 4.8) + (q22 * 4.8)) + (t19 + (t20 + (q11 * t25)))));
    cm[0][1] = t24;
    cm[0][2] = t16;
    cm[0][3] = t17;
    cm[0][4] = t18;
    cm[1][0] = t24;
    cm[1][1] = t21;
    cm[1][2] = t15;
    cm[1][3] = 2.0;
    cm[1][4] = -2.0;
    cm[2][0] = t16;
    cm[2][1] = t15;
    cm[2][2] = 4.0;
    cm[2][3] = t2;
    cm[2][4] = t3;
    cm[3][0] = t17;
    cm[3][1] = 2.0;
    cm[3][2] = t2;
    cm[3][3] = 4.0;
    cm[3][4] = -4.0;
    cm[4][0] = t18;
    cm[4][1] = -2.0;
    cm[4][2] = t3;
    cm[4][3] = -4.0;
    cm[4][4] = 4.0;
}

/// Christoffel Coriolis matrix split by payload mass: H = H0 + m·CH, so Ṁ − 2H is skew.
pub fn coriolis_matrix(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0: &mut [[f64; DOF]; DOF],
    ch: &mut [[f64; DOF]; DOF],
) {
    let theta1_dot = zeta_dot[0];
    let q11 = zeta[2];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t0 = q21 * 2.348975268118877;
    let t1 = q22 * 1.3018076853321572;
    let t2 = t0 + t1;
    let t3 = c2 * t2;
    let t4 = s2 * 1.5;
    let t5 = t3 + (q11 * 12.4 + t4);
    let t6 = q11 * c2;
    let t7 = q21 * 1.5;
    let t8 = t7 - (s2 * 1.4093851608713261) + (2.348975268118877 * t6);
    let theta2_dot = zeta_dot[1];
    let t9 = theta1_dot + theta2_dot;
    let t10 = q22 * 1.5;
    let t11 = t10 - (s2 * 0.7810846111992943) + (1.3018076853321572 * t6);
    let q21_dot = zeta_dot[3];
    let q22_dot = zeta_dot[4];
    let t12 = t3 + t4;
    let t13 = s2 * t9;
    let t14 = -t13;
    let t15 = theta1_dot * s2;
    let t16 = q21 - q22;
    let t17 = q11 * 4.0;
    let t18 = s2 * 2.0;
    let t19 = c2 * t16 * 4.0;
    let t20 = t17 + t18 + t19;
    let t21 = q21 * 4.0;
    let t22 = q22 * 4.0;
    let t23 = t21 - t22;
    let t24 = t23 - (s2 * 2.4) + (c2 * t17);
    let t25 = -t24;
    let t26 = t18 + t19;
    let t27 = t9 * t23;
    let t28 = t9 * (-t23);
    let t29 = s2 * (2.348975268118877 * q21_dot + (1.3018076853321572 * q22_dot));
    let t30 = c2 * q21;
    let t31 = c2 * q22;
    let t32 = -t16;
    let t33 = 4.0 * (q21_dot * t16) + (4.0 * (q22_dot * t32));
    let t34 = 4.0 * (s2 * (q21_dot - q22_dot));
    let t35 = s2 * (q11 * q21);
    let t36 = s2 * (q11 * q22);
    let t37 = t8 * q21_dot + (t11 * q22_dot);
    let q11_dot = zeta_dot[2];
    let t38 = s2 * q11_dot;
    let t39 = q21_dot * t24 + (q22_dot * t25);
    let t40 = 4.0 * t38;
    let t41 = c2 * (q11 * 1.5 - (q21 * 1.4093851608713261) - (q22 * 0.7810846111992943))
        - (s2 * (0.8999999999999999 + (q11 * t2)));
    let t42 = c2 * (q11 * 2.0 - (q21 * 2.4) + (q22 * 2.4)) - (s2 * (1.2 + (t16 * t17)));
    h0[0][0] = t5 * q11_dot + (t37 + (theta2_dot * t41));
    h0[0][1] = t9
        * (1.5 * t6 - (s2 * 0.8999999999999999) - (2.348975268118877 * t35)
            - (1.4093851608713261 * t30) - (1.3018076853321572 * t36)
            - (0.7810846111992943 * t31)) + t37;
    h0[0][2] = theta1_dot * t5;
    h0[0][3] = t8 * t9;
    h0[0][4] = t9 * t11;
    h0[1][0] = t12 * q11_dot + (theta1_dot * (-t41) + (t7 * q21_dot + (t10 * q22_dot)));
    h0[1][1] = 1.5 * (q21 * q21_dot + (q22 * q22_dot));
    h0[1][2] = theta1_dot * t12;
    h0[1][3] = t7 * t9;
    h0[1][4] = t9 * t10;
    h0[2][0] = theta1_dot * (-t5) + (theta2_dot * (-t12)) - t29;
    h0[2][1] = t9 * (s2 * -1.5 - (c2 * t0) - (c2 * t1)) - t29;
    h0[2][2] = 0.0;
    h0[2][3] = 2.348975268118877 * t14;
    h0[2][4] = 1.3018076853321572 * t14;
    h0[3][0] = theta1_dot * (-t8) - (t7 * theta2_dot) + (2.348975268118877 * t38);
    h0[3][1] = 1.5 * (-(q21 * t9));
    h0[3][2] = 2.348975268118877 * t15;
    h0[3][3] = 0.0;
    h0[3][4] = 0.0;
    h0[4][0] = theta1_dot * (-t11) + (1.3018076853321572 * t38 - (theta2_dot * t10));
    h0[4][1] = 1.5 * (-(q22 * t9));
    h0[4][2] = 1.3018076853321572 * t15;
    h0[4][3] = 0.0;
    h0[4][4] = 0.0;
    ch[0][0] = t20 * q11_dot + (t39 + (theta2_dot * t42));
    ch[0][1] = t9
        * (t6 * 2.0 - (s2 * 1.2) - (4.0 * t35) - (2.4 * t30) + (4.0 * t36) + (2.4 * t31))
        + t39;
    ch[0][2] = theta1_dot * t20;
    ch[0][3] = t9 * t24;
    ch[0][4] = t9 * t25;
    ch[1][0] = t26 * q11_dot + (t33 + (theta1_dot * (-t42)));
    ch[1][1] = t33;
    ch[1][2] = theta1_dot * t26;
    ch[1][3] = t27;
    ch[1][4] = t28;
    ch[2][0] = theta1_dot * (-t20) + (theta2_dot * (-t26)) - t34;
    ch[2][1] = t9 * (c2 * t22 - t18 - (c2 * t21)) - t34;
    ch[2][2] = 0.0;
    ch[2][3] = t14 * 4.0;
    ch[2][4] = t13 * 4.0;
    ch[3][0] = theta1_dot * t25 + t40 + (4.0 * (theta2_dot * t32));
    ch[3][1] = t28;
    ch[3][2] = t15 * 4.0;
    ch[3][3] = 0.0;
    ch[3][4] = 0.0;
    ch[4][0] = theta1_dot * t24 - t40 + (4.0 * (theta2_dot * t16));
    ch[4][1] = t27;
    ch[4][2] = t15 * -4.0;
    ch[4][3] = 0.0;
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
    let theta1_dot = zeta_dot[0];
    let q22_dot = zeta_dot[4];
    let q22 = zeta[4];
    let s2 = trig.sin[1];
    let q11 = zeta[2];
    let c2 = trig.cos[1];
    let t0 = q11 * c2;
    let t1 = q22 * 3.0;
    let t2 = q22_dot * (t1 - (s2 * 1.5621692223985886) + (t0 * 2.6036153706643144));
    let q21_dot = zeta_dot[3];
    let q21 = zeta[3];
    let t3 = 3.0 * q21;
    let t4 = q21_dot * (t3 - (s2 * 2.8187703217426523) + (t0 * 4.697950536237754));
    let q11_dot = zeta_dot[2];
    let t5 = q21 * 4.697950536237754 + (q22 * 2.6036153706643144);
    let t6 = c2 * t5;
    let t7 = s2 * 3.0;
    let theta2_dot = zeta_dot[1];
    let t8 = q21 * 2.348975268118877 + (q22 * 1.3018076853321572);
    let t9 = s2 * (q11 * t8 + 0.8999999999999999)
        - (c2 * (q11 * 1.5 - (q21 * 1.4093851608713261) - (q22 * 0.7810846111992943)));
    let t10 = t6 + t7;
    let t11 = 3.0 * (q21_dot * q21 + (q22_dot * q22));
    let t12 = s2 * (q21_dot * 4.697950536237754 + (q22_dot * 2.6036153706643144));
    let t13 = c2 * t8 + (s2 * 1.5);
    let t14 = theta2_dot * theta2_dot;
    let t15 = q21 * 1.5;
    let t16 = s2 * q11_dot;
    let t17 = q22 * 1.5;
    let t18 = q22 * 8.0 - (q21 * 8.0) + (s2 * 4.8) - (t0 * 8.0);
    let t19 = q22_dot * t18;
    let t20 = q21_dot * (-t18);
    let t21 = q21 - q22;
    let t22 = c2 * t21;
    let t23 = q11 * 8.0;
    let t24 = s2 * 4.0;
    let t25 = 8.0 * t22;
    let t26 = s2 * (1.2 + (4.0 * (q11 * t21)))
        - (c2 * (q11 * 2.0 - (q21 * 2.4) + (q22 * 2.4)));
    let t27 = q11 * 4.0;
    let t28 = t24 + t25;
    let t29 = 8.0 * (q21_dot * t21 + (q22_dot * (-t21)));
    let t30 = s2 * 2.0 + (t22 * 4.0);
    let t31 = 8.0 * (s2 * (q21_dot - q22_dot));
    let t32 = t14 * t21;
    let t33 = theta1_dot
        * (theta1_dot * (q22 * 4.0 - (q21 * 4.0) + (s2 * 2.4) - (c2 * t27))
            + (8.0 * (t16 - (theta2_dot * t21))));
    h0v[0] = theta1_dot * (q11_dot * (t6 + (q11 * 24.8 + t7)) + (t2 + t4))
        - (theta2_dot
            * (theta1_dot
                * (s2 * (q11 * t5 + 1.7999999999999998)
                    - (c2
                        * (q11 * 3.0 - (q21 * 2.8187703217426523)
                            - (q22 * 1.5621692223985886))))
                + (theta2_dot * t9 - t2 - t4)));
    h0v[1] = theta1_dot * (q11_dot * t10 + (theta1_dot * t9 + t11)) + (theta2_dot * t11);
    h0v[2] = (-(theta2_dot * (t12 + (theta2_dot * t13))))
        - (theta1_dot
            * (theta2_dot * t10 + (t12 + (theta1_dot * (t13 + (q11 * 12.4))))));
    h0v[3] = theta1_dot
        * (theta1_dot * (s2 * 1.4093851608713261 - t15 - (t0 * 2.348975268118877))
            - (t3 * theta2_dot) + (4.697950536237754 * t16)) - (t14 * t15);
    h0v[4] = theta1_dot
        * (theta1_dot * (s2 * 0.7810846111992943 - t17 - (t0 * 1.3018076853321572))
            + (2.6036153706643144 * t16 - (t1 * theta2_dot))) - (t14 * t17);
    chv[0] = theta1_dot * (q11_dot * (t23 + t24 + t25) + (t19 + t20))
        - (theta2_dot
            * (theta1_dot
                * (s2 * (2.4 + (t21 * t23)) - (c2 * (t27 - (q21 * 4.8) + (q22 * 4.8))))
                + (theta2_dot * t26 - t19 - t20)));
    chv[1] = theta1_dot * (q11_dot * t28 + (theta1_dot * t26 + t29))
        + (theta2_dot * t29);
    chv[2] = (-(theta2_dot * (theta2_dot * t30 + t31)))
        - (theta1_dot * (theta2_dot * t28 + (t31 + (theta1_dot * (t27 + t30)))));
    chv[3] = t33 + (4.0 * (-t32));
    chv[4] = 4.0 * t32 - t33;
}

/// Partial derivatives `dm0[k] = ∂M0/∂ζk`, `dcm[k] = ∂Cm/∂ζk`, for the joint-space model (docs/model.md §3).
pub fn mass_matrix_partials(
    zeta: &[f64; DOF],
    trig: &Trig,
    dm0: &mut [[[f64; DOF]; DOF]; DOF],
    dcm: &mut [[[f64; DOF]; DOF]; DOF],
) {
    let s2 = trig.sin[1];
    let t0 = s2 * -2.348975268118877;
    let t1 = s2 * -1.3018076853321572;
    let t2 = s2 * 2.348975268118877;
    let t3 = s2 * 1.3018076853321572;
    let q21 = zeta[3];
    let t4 = q21 * 3.0;
    let q22 = zeta[4];
    let t5 = 3.0 * q22;
    let t6 = s2 * -4.0;
    let t7 = s2 * 4.0;
    let t8 = q21 - q22;
    let t9 = t8 * 8.0;
    let q11 = zeta[2];
    let t10 = q21 * 4.697950536237754 + (q22 * 2.6036153706643144);
    let c2 = trig.cos[1];
    let t11 = 2.348975268118877 * q21 + (1.3018076853321572 * q22);
    let t12 = c2 * (q11 * 1.5 - (q21 * 1.4093851608713261) - (q22 * 0.7810846111992943))
        - (s2 * (q11 * t11 + 0.8999999999999999));
    let t13 = s2 * -1.5 - (c2 * t11);
    let t14 = q11 * c2;
    let t15 = 2.348975268118877 * t14 - (s2 * 1.4093851608713261);
    let t16 = 1.3018076853321572 * t14 - (s2 * 0.7810846111992943);
    let t17 = -t13;
    let t18 = 4.0 * q11;
    let t19 = c2 * (q11 * 2.0 - (q21 * 2.4) + (q22 * 2.4)) - (s2 * (1.2 + (t8 * t18)));
    let t20 = s2 * -2.0 - (4.0 * (t8 * c2));
    let t21 = c2 * t18 - (s2 * 2.4);
    let t22 = -t21;
    let t23 = -t20;
    let t24 = t4 + t15;
    let t25 = t5 + t16;
    let t26 = 8.0 * q11;
    let t27 = q21 * 8.0;
    let t28 = q22 * 8.0;
    let t29 = t27 - t28 - (s2 * 4.8) + (c2 * t26);
    let t30 = t21 + t27 - t28;
    let t31 = -t30;
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[1][0][0] = c2
        * (3.0 * q11 - (q21 * 2.8187703217426523) - (q22 * 1.5621692223985886))
        - (s2 * (q11 * t10 + 1.7999999999999998));
    dm0[1][0][1] = t12;
    dm0[1][0][2] = t13;
    dm0[1][0][3] = t15;
    dm0[1][0][4] = t16;
    dm0[1][1][0] = t12;
    dm0[1][1][2] = t13;
    dm0[1][2][0] = t13;
    dm0[1][2][1] = t13;
    dm0[1][2][3] = t0;
    dm0[1][2][4] = t1;
    dm0[1][3][0] = t15;
    dm0[1][3][2] = t0;
    dm0[1][4][0] = t16;
    dm0[1][4][2] = t1;
    dm0[2][0][0] = t10 * c2 + (q11 * 24.8 + (s2 * 3.0));
    dm0[2][0][1] = t17;
    dm0[2][0][3] = t2;
    dm0[2][0][4] = t3;
    dm0[2][1][0] = t17;
    dm0[2][3][0] = t2;
    dm0[2][4][0] = t3;
    dm0[3][0][0] = t4 - (s2 * 2.8187703217426523) + (4.697950536237754 * t14);
    dm0[3][0][1] = t24;
    dm0[3][0][2] = t0;
    dm0[3][1][0] = t24;
    dm0[3][1][1] = t4;
    dm0[3][1][2] = t0;
    dm0[3][2][0] = t0;
    dm0[3][2][1] = t0;
    dm0[4][0][0] = t5 - (s2 * 1.5621692223985886) + (2.6036153706643144 * t14);
    dm0[4][0][1] = t25;
    dm0[4][0][2] = t1;
    dm0[4][1][0] = t25;
    dm0[4][1][1] = t5;
    dm0[4][1][2] = t1;
    dm0[4][2][0] = t1;
    dm0[4][2][1] = t1;
    dcm[1][0][0] = c2 * (t18 - (q21 * 4.8) + (q22 * 4.8)) - (s2 * (2.4 + (t9 * q11)));
    dcm[1][0][1] = t19;
    dcm[1][0][2] = t20;
    dcm[1][0][3] = t21;
    dcm[1][0][4] = t22;
    dcm[1][1][0] = t19;
    dcm[1][1][2] = t20;
    dcm[1][2][0] = t20;
    dcm[1][2][1] = t20;
    dcm[1][2][3] = t6;
    dcm[1][2][4] = t7;
    dcm[1][3][0] = t21;
    dcm[1][3][2] = t6;
    dcm[1][4][0] = t22;
    dcm[1][4][2] = t7;
    dcm[2][0][0] = t7 + t26 + (t9 * c2);
    dcm[2][0][1] = t23;
    dcm[2][0][3] = t7;
    dcm[2][0][4] = t6;
    dcm[2][1][0] = t23;
    dcm[2][3][0] = t7;
    dcm[2][4][0] = t6;
    dcm[3][0][0] = t29;
    dcm[3][0][1] = t30;
    dcm[3][0][2] = t6;
    dcm[3][1][0] = t30;
    dcm[3][1][1] = t9;
    dcm[3][1][2] = t6;
    dcm[3][2][0] = t6;
    dcm[3][2][1] = t6;
    dcm[4][0][0] = -t29;
    dcm[4][0][1] = t31;
    dcm[4][0][2] = t7;
    dcm[4][1][0] = t31;
    dcm[4][1][1] = 8.0 * (-t8);
    dcm[4][1][2] = t7;
    dcm[4][2][0] = t7;
    dcm[4][2][1] = t7;
}

/// Payload point r_p(ζ) in the inertial frame, the fixed base's mount at the origin (m) (docs/model.md §2): the last link's end point `(l0, 0) + Σi R(αi)(li, Σj φij(li) qij)`, lengths in [`parameters`], tip values φij(li) in [`modal`] (zero on pinned-pinned links).
pub fn payload_position(zeta: &[f64; DOF], trig: &Trig) -> [f64; 2] {
    let c1 = trig.cos[0];
    let q11 = zeta[2];
    let s1 = trig.sin[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t0 = c1 * c2 - (s1 * s2);
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t1 = q21 - q22;
    let t2 = s1 * c2 + (c1 * s2);
    [
        t0 + (c1 * 1.2 - (q11 * s1 * 2.0)) - (t1 * t2 * 2.0),
        t2 + (s1 * 1.2 + (2.0 * (c1 * q11))) + (2.0 * (t0 * t1)),
    ]
}

/// J_p = ∂r_p/∂ζ (2 × DOF, jp[axis][coordinate]); Cm = J_pᵀ J_p.
pub fn payload_jacobian(zeta: &[f64; DOF], trig: &Trig, jp: &mut [[f64; DOF]; 2]) {
    let s1 = trig.sin[0];
    let c1 = trig.cos[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t0 = s1 * c2 + (c1 * s2);
    let t1 = t0 * 2.0;
    let t2 = c1 * 2.0;
    let t3 = c1 * c2 - (s1 * s2);
    let t4 = 2.0 * t3;
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t5 = q21 - q22;
    let t6 = (-t0) - (t4 * t5);
    let t7 = t3 - (t1 * t5);
    let q11 = zeta[2];
    jp[0][0] = t6 - (s1 * 1.2) - (t2 * q11);
    jp[0][1] = t6;
    jp[0][2] = s1 * -2.0;
    jp[0][3] = -2.0 * t0;
    jp[0][4] = t1;
    jp[1][0] = t7 + (c1 * 1.2) - (2.0 * (s1 * q11));
    jp[1][1] = t7;
    jp[1][2] = t2;
    jp[1][3] = t4;
    jp[1][4] = -2.0 * t3;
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
                modal::LINK2_MODE1_BETA,
                modal::LINK2_MODE1_SIGMA,
                modal::LINK2_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        2 => {
            clamped_free(
                modal::LINK2_MODE2_BETA,
                modal::LINK2_MODE2_SIGMA,
                modal::LINK2_MODE2_ONE_MINUS_SIGMA,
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
    pub const LINK1_MODE1_BETA: f64 = 1.5625867239266342;
    /// Link 1, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 1, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 1, mode 1: tip deflection φ(l).
    pub const LINK1_MODE1_TIP: f64 = 2.0;
    /// Link 1, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE1_INTEGRAL: f64 = 0.9395901072475505;
    /// Link 1, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE1_FIRST_MOMENT: f64 = 0.8191090709422713;
    /// Link 1, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK1_MODE1_STIFFNESS: f64 = 286.16581871125436;
    /// Link 2, mode 1: wavenumber β (1/m).
    pub const LINK2_MODE1_BETA: f64 = 1.8751040687119611;
    /// Link 2, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 2, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 2, mode 1: tip deflection φ(l).
    pub const LINK2_MODE1_TIP: f64 = 2.0;
    /// Link 2, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE1_INTEGRAL: f64 = 0.7829917560396257;
    /// Link 2, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE1_FIRST_MOMENT: f64 = 0.5688257437099107;
    /// Link 2, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE1_STIFFNESS: f64 = 370.87090104978563;
    /// Link 2, mode 2: wavenumber β (1/m).
    pub const LINK2_MODE2_BETA: f64 = 4.694091132974175;
    /// Link 2, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE2_SIGMA: f64 = 1.0184673187592195;
    /// Link 2, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE2_ONE_MINUS_SIGMA: f64 = -0.018467318759219403;
    /// Link 2, mode 2: tip deflection φ(l).
    pub const LINK2_MODE2_TIP: f64 = -2.0;
    /// Link 2, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE2_INTEGRAL: f64 = 0.43393589511071906;
    /// Link 2, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE2_FIRST_MOMENT: f64 = 0.0907667868863868;
    /// Link 2, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE2_STIFFNESS: f64 = 14565.564555401135;
}

/// Physical parameters of the model file.
pub mod parameters {
    /// Base centre of mass to joint 1 (m).
    pub const JOINT_OFFSET: f64 = 0.0;
    /// Number of links.
    pub const LINKS: usize = 2;
    /// Link lengths l (m).
    pub const LENGTH: [f64; LINKS] = [1.2, 1.0];
    /// Linear densities ρ (kg/m).
    pub const DENSITY: [f64; LINKS] = [2.0, 1.5];
    /// Flexural rigidities EI (N·m²), 0 for rigid links.
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [40.0, 30.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [0.0, 1.0];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [1, 2];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = ["clamped-free", "clamped-free"];
}
