//! The model's dynamics; see the crate documentation. Generated from models/shen2023.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 9;

/// Number of links.
pub const LINKS: usize = 2;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 4;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [2, 2];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [0, 0, 1, 1];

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
pub const COORDINATES: [&str; DOF] = [
    "x0",
    "y0",
    "theta0",
    "theta1",
    "theta2",
    "q11",
    "q12",
    "q21",
    "q22",
];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [2, 3, 4];

/// True when the base is free-floating (ζ starts with x0, y0, θ0).
pub const FREE_FLOATING: bool = true;

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi βij⁴ li.
pub const STIFFNESS: [f64; DOF] = [
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    608.8068189625152,
    9740.909103400243,
    39.559562778643794,
    1553.660219242788,
];

/// Largest payload mass the model file allows (kg): its `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = 20.0;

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
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = t0 * -7.202530529256849;
    let t2 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t3 = t0 * c2 + (t2 * s2);
    let t4 = t3 * -2.3489752681188767;
    let t5 = t3 * -1.301807685332157;
    let t6 = t2 * 7.202530529256849;
    let t7 = t2 * c2 - (t0 * s2);
    let t8 = t7 * 2.3489752681188767;
    let t9 = t7 * 1.301807685332157;
    let t10 = 7.202530529256849 + (c1 * 14.405061058513699);
    let t11 = c2 * 4.697950536237753;
    let t12 = 4.26619307782433 + t11;
    let t13 = c2 * 2.603615370664314;
    let t14 = 0.6807509016479004 + t13;
    let t15 = t3 * -2.0;
    let t16 = t3 * 2.0;
    let t17 = t7 * 2.0;
    let t18 = t7 * -2.0;
    let t19 = c2 * 4.0;
    let t20 = 5.0 + t19;
    let t21 = c2 * -4.0 - 5.0;
    let q21 = zeta[7];
    let q22 = zeta[8];
    let t22 = 2.3489752681188767 * q21 + (1.301807685332157 * q22);
    let t23 = t3 * -3.75 - (t7 * t22);
    let t24 = t7 * 3.75 - (t3 * t22);
    let t25 = c1 * c2 - (s1 * s2);
    let t26 = 4.26619307782433 + (t11 + (4.697950536237753 * t25));
    let t27 = 0.6807509016479004 + (t13 + (2.603615370664314 * t25));
    let t28 = q22 * q22;
    let t29 = 3.0 * (q21 * q21);
    let t30 = 3.0 * t28;
    let t31 = 6.249999999999999 + (t29 + t30);
    let t32 = q21 - q22;
    let t33 = t3 * -2.5 - (t17 * t32);
    let t34 = t7 * 2.5 - (t16 * t32);
    let t35 = 5.0 + (t19 + (4.0 * t25));
    let t36 = -t35;
    let t37 = q21 * (4.0 * q21 - (8.0 * q22));
    let t38 = 4.0 * t28;
    let t39 = 6.25 + (t37 + t38);
    let t40 = t33 - (t0 * 2.0);
    let t41 = t34 + (t2 * 2.0);
    let q11 = zeta[5];
    let t42 = t23 - (t0 * 19.0) - (t6 * q11);
    let t43 = t24 + (t2 * 19.0) - (7.202530529256849 * (t0 * q11));
    let t44 = 4.697950536237753 * q21 + (2.603615370664314 * q22);
    let t45 = t31 + (c2 * 7.5) - (s2 * t44);
    let t46 = t40 - (s0 * 2.0);
    let t47 = t41 + (c0 * 2.0);
    let t48 = s2 * t32;
    let t49 = c2 * 10.0;
    let t50 = 8.0 * t48;
    let t51 = 10.25 + (t37 + (t38 + t49) - t50);
    let t52 = t39 + (c2 * 5.0) - (4.0 * t48);
    let t53 = t42 - (s0 * 37.0);
    let t54 = t43 + (c0 * 37.0);
    let t55 = s1 * c2 + (c1 * s2);
    let t56 = t44 * t55;
    let t57 = t25 * 7.5;
    let t58 = t45 + t57 - t56;
    let q12 = zeta[6];
    let t59 = q21 * 9.395901072475507 + (q22 * 5.207230741328628);
    let t60 = s2 * t59;
    let t61 = 8.0 * (q12 * q12);
    let t62 = c2 * 15.0;
    let t63 = t32 * t55;
    let t64 = 5.0 * t25;
    let t65 = 4.0 * t63;
    let t66 = t52 + t64 - t65;
    let t67 = t64 + (t51 + (c1 * 4.0)) - t65;
    let t68 = 8.0 * q11;
    let t69 = 38.916666666666664
        + (t30 + (t29 + (t62 + (t57 + (t61 + (c1 * 38.0))))) - t60
            - (q11 * (s1 * 14.405061058513699 - t68)) - t56);
    m0[0][0] = 58.5;
    m0[0][1] = 0.0;
    m0[0][2] = t53;
    m0[0][3] = t42;
    m0[0][4] = t23;
    m0[0][5] = t1;
    m0[0][6] = 0.0;
    m0[0][7] = t4;
    m0[0][8] = t5;
    m0[1][0] = 0.0;
    m0[1][1] = 58.5;
    m0[1][2] = t54;
    m0[1][3] = t43;
    m0[1][4] = t24;
    m0[1][5] = t6;
    m0[1][6] = 0.0;
    m0[1][7] = t8;
    m0[1][8] = t9;
    m0[2][0] = t53;
    m0[2][1] = t54;
    m0[2][2] = 147.91666666666666
        + (t30 + (t29 + (t62 + (t61 + (c1 * 76.0) + (t25 * 15.0))))
            - (q11 * (s1 * 28.810122117027397 - t68)) - t60 - (t55 * t59));
    m0[2][3] = t69;
    m0[2][4] = t58;
    m0[2][5] = t10;
    m0[2][6] = -3.6012652646284247;
    m0[2][7] = t26;
    m0[2][8] = t27;
    m0[3][0] = t42;
    m0[3][1] = t43;
    m0[3][2] = t69;
    m0[3][3] = 38.916666666666664
        + (t30 + (t29 + (8.0 * (q11 * q11) + t61 + t62)) - t60);
    m0[3][4] = t45;
    m0[3][5] = 7.202530529256849;
    m0[3][6] = -3.6012652646284247;
    m0[3][7] = t12;
    m0[3][8] = t14;
    m0[4][0] = t23;
    m0[4][1] = t24;
    m0[4][2] = t58;
    m0[4][3] = t45;
    m0[4][4] = t31;
    m0[4][5] = 0.0;
    m0[4][6] = 0.0;
    m0[4][7] = 4.26619307782433;
    m0[4][8] = 0.6807509016479004;
    m0[5][0] = t1;
    m0[5][1] = t6;
    m0[5][2] = t10;
    m0[5][3] = 7.202530529256849;
    m0[5][4] = 0.0;
    m0[5][5] = 8.0;
    m0[5][6] = 0.0;
    m0[5][7] = 0.0;
    m0[5][8] = 0.0;
    m0[6][0] = 0.0;
    m0[6][1] = 0.0;
    m0[6][2] = -3.6012652646284247;
    m0[6][3] = -3.6012652646284247;
    m0[6][4] = 0.0;
    m0[6][5] = 0.0;
    m0[6][6] = 8.0;
    m0[6][7] = 0.0;
    m0[6][8] = 0.0;
    m0[7][0] = t4;
    m0[7][1] = t8;
    m0[7][2] = t26;
    m0[7][3] = t12;
    m0[7][4] = 4.26619307782433;
    m0[7][5] = 0.0;
    m0[7][6] = 0.0;
    m0[7][7] = 3.0;
    m0[7][8] = 0.0;
    m0[8][0] = t5;
    m0[8][1] = t9;
    m0[8][2] = t27;
    m0[8][3] = t14;
    m0[8][4] = 0.6807509016479004;
    m0[8][5] = 0.0;
    m0[8][6] = 0.0;
    m0[8][7] = 0.0;
    m0[8][8] = 3.0;
    cm[0][0] = 1.0;
    cm[0][1] = 0.0;
    cm[0][2] = t46;
    cm[0][3] = t40;
    cm[0][4] = t33;
    cm[0][5] = 0.0;
    cm[0][6] = 0.0;
    cm[0][7] = t15;
    cm[0][8] = t16;
    cm[1][0] = 0.0;
    cm[1][1] = 1.0;
    cm[1][2] = t47;
    cm[1][3] = t41;
    cm[1][4] = t34;
    cm[1][5] = 0.0;
    cm[1][6] = 0.0;
    cm[1][7] = t17;
    cm[1][8] = t18;
    cm[2][0] = t46;
    cm[2][1] = t47;
    cm[2][2] = 14.25
        + (t37 + (t38 + (t49 + (c1 * 8.0 + (t25 * 10.0)))) - t50 - (8.0 * t63));
    cm[2][3] = t67;
    cm[2][4] = t66;
    cm[2][5] = 0.0;
    cm[2][6] = 0.0;
    cm[2][7] = t35;
    cm[2][8] = t36;
    cm[3][0] = t40;
    cm[3][1] = t41;
    cm[3][2] = t67;
    cm[3][3] = t51;
    cm[3][4] = t52;
    cm[3][5] = 0.0;
    cm[3][6] = 0.0;
    cm[3][7] = t20;
    cm[3][8] = t21;
    cm[4][0] = t33;
    cm[4][1] = t34;
    cm[4][2] = t66;
    cm[4][3] = t52;
    cm[4][4] = t39;
    cm[4][5] = 0.0;
    cm[4][6] = 0.0;
    cm[4][7] = 5.0;
    cm[4][8] = -5.0;
    cm[5][0] = 0.0;
    cm[5][1] = 0.0;
    cm[5][2] = 0.0;
    cm[5][3] = 0.0;
    cm[5][4] = 0.0;
    cm[5][5] = 0.0;
    cm[5][6] = 0.0;
    cm[5][7] = 0.0;
    cm[5][8] = 0.0;
    cm[6][0] = 0.0;
    cm[6][1] = 0.0;
    cm[6][2] = 0.0;
    cm[6][3] = 0.0;
    cm[6][4] = 0.0;
    cm[6][5] = 0.0;
    cm[6][6] = 0.0;
    cm[6][7] = 0.0;
    cm[6][8] = 0.0;
    cm[7][0] = t15;
    cm[7][1] = t17;
    cm[7][2] = t35;
    cm[7][3] = t20;
    cm[7][4] = 5.0;
    cm[7][5] = 0.0;
    cm[7][6] = 0.0;
    cm[7][7] = 4.0;
    cm[7][8] = -4.0;
    cm[8][0] = t16;
    cm[8][1] = t18;
    cm[8][2] = t36;
    cm[8][3] = t21;
    cm[8][4] = -5.0;
    cm[8][5] = 0.0;
    cm[8][6] = 0.0;
    cm[8][7] = -4.0;
    cm[8][8] = 4.0;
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
    let t2 = s0 * c1 + (c0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t3 = t0 * c2 - (t2 * s2);
    let theta2_dot = zeta_dot[4];
    let t4 = t1 + theta2_dot;
    let t5 = t3 * t4;
    let t6 = -t5;
    let t7 = t2 * c2 + (t0 * s2);
    let t8 = t4 * t7;
    let t9 = -t8;
    let q11 = zeta[5];
    let t10 = q11 * 8.0;
    let t11 = t10 - (s1 * 14.405061058513699);
    let q12 = zeta[6];
    let t12 = t1 * q12;
    let t13 = 8.0 * t12;
    let q21 = zeta[7];
    let t14 = s1 * c2 + (c1 * s2);
    let t15 = q21 * 3.0;
    let t16 = s2 * 4.697950536237753;
    let t17 = t15 - (t14 * 4.697950536237753) - t16;
    let q22 = zeta[8];
    let t18 = 3.0 * q22;
    let t19 = s2 * 2.603615370664314;
    let t20 = t18 - (t14 * 2.603615370664314) - t19;
    let t21 = t15 - t16;
    let t22 = t18 - t19;
    let q21_dot = zeta_dot[7];
    let q22_dot = zeta_dot[8];
    let t23 = 3.0 * (q21 * q21_dot + (q22 * q22_dot));
    let t24 = 8.0 * (-t12);
    let t25 = q21 * 4.0;
    let t26 = q22 * 4.0;
    let t27 = t25 - t26;
    let t28 = s2 * 4.0;
    let t29 = t27 - (t14 * 4.0) - t28;
    let t30 = t27 - t28;
    let t31 = -t30;
    let t32 = t4 * t27;
    let t33 = t4 * (-t27);
    let t34 = 2.3489752681188767 * q21_dot + (1.301807685332157 * q22_dot);
    let t35 = t3 * t34;
    let t36 = t7 * q21;
    let t37 = t7 * q22;
    let t38 = t3 * 3.75;
    let t39 = 2.3489752681188767 * t36 - t38 + (1.301807685332157 * t37);
    let t40 = t7 * t34;
    let t41 = t3 * q21;
    let t42 = t3 * q22;
    let t43 = t7 * -3.75;
    let t44 = t43 - (2.3489752681188767 * t41) - (1.301807685332157 * t42);
    let t45 = s2 * 7.5;
    let t46 = t45 + (4.697950536237753 * (c2 * q21)) + (2.603615370664314 * (c2 * q22));
    let t47 = -t21;
    let t48 = theta2_dot * t15;
    let t49 = -t22;
    let t50 = theta2_dot * t18;
    let t51 = q21_dot - q22_dot;
    let t52 = t3 * 2.5;
    let t53 = 2.0 * t36 - t52 - (2.0 * t37);
    let t54 = 2.0 * (t3 * t51);
    let t55 = 2.0 * t42 - (t7 * 2.5) - (2.0 * t41);
    let t56 = 2.0 * (t7 * t51);
    let t57 = q21 - q22;
    let t58 = -t57;
    let t59 = 4.0 * (q21_dot * t57) + (4.0 * (q22_dot * t58));
    let t60 = 4.0 * (theta2_dot * t58);
    let t61 = 4.0 * (theta2_dot * t57);
    let t62 = t17 * q21_dot;
    let t63 = t20 * q22_dot;
    let t64 = c1 * c2 - (s1 * s2);
    let t65 = -t46;
    let t66 = t14 * 7.5;
    let t67 = t21 * q21_dot;
    let t68 = t22 * q22_dot;
    let t69 = 2.0 * (t7 * t57) - t52;
    let t70 = theta2_dot * t69;
    let t71 = t0 * 2.0;
    let t72 = t7 * -2.5 - (2.0 * (t3 * t57));
    let t73 = theta2_dot * t72;
    let t74 = t2 * 2.0;
    let t75 = t57 - t14 - s2;
    let t76 = -t75;
    let t77 = t26 * t64;
    let t78 = t14 * 5.0;
    let t79 = s2 * 5.0;
    let t80 = t25 * t64;
    let t81 = c2 * t25;
    let t82 = c2 * t26;
    let t83 = 4.0 * (q21_dot * t75);
    let t84 = 4.0 * (q22_dot * t76);
    let t85 = 4.0 * (c2 * t57);
    let t86 = s2 * -5.0 - t85;
    let t87 = t57 - s2;
    let t88 = -t87;
    let t89 = 4.0 * (q21_dot * t87);
    let t90 = 4.0 * (q22_dot * t88);
    let t91 = theta2_dot * t86 + t89 + t90;
    let t92 = t82 - t79 - t81;
    let q11_dot = zeta_dot[5];
    let t93 = 2.3489752681188767 * q21 + (1.301807685332157 * q22);
    let t94 = t7 * t93 - t38;
    let t95 = theta2_dot * t94;
    let t96 = t0 * 19.0;
    let t97 = 7.202530529256849 * (t2 * q11);
    let t98 = 7.202530529256849 * (t0 * q11_dot);
    let t99 = t43 - (t3 * t93);
    let t100 = theta2_dot * t99;
    let t101 = t2 * 19.0;
    let t102 = 7.202530529256849 * (t0 * q11);
    let t103 = 7.202530529256849 * (t2 * q11_dot);
    let t104 = q21 * 4.697950536237753;
    let t105 = q22 * 2.603615370664314;
    let t106 = t104 + t105;
    let t107 = t64 * t106;
    let t108 = c2 * t106;
    let t109 = s2 + t14;
    let t110 = t45 + t108;
    let t111 = 4.0 * (t57 * t64);
    let t112 = s1 * -4.0 - t78 - t111;
    let t113 = -t109;
    let t114 = theta2_dot * (5.0 * t113 - t111 - t85);
    let q12_dot = zeta_dot[6];
    let t115 = 8.0 * (q12 * q12_dot);
    let t116 = theta2_dot * (-t110) + (t68 + (t67 + (t115 + (t10 * q11_dot))));
    let t117 = s1 * -38.0 - t66 - (14.405061058513699 * (c1 * q11));
    let t118 = t117 - t107;
    let t119 = theta2_dot * (7.5 * t113 - t107 - t108);
    let t120 = t63 + (t62 + (t115 + (t11 * q11_dot)));
    h0[0][0] = 0.0;
    h0[0][1] = 0.0;
    h0[0][2] = t95
        + (theta1_dot * (t97 + (t94 - t96))
            + (theta0_dot * (t97 + (t94 - (c0 * 37.0) - t96)) - t98)) - t35;
    h0[0][3] = t1 * (t39 - t96 + t97) + (t95 - t98 - t35);
    h0[0][4] = t4 * t39 - t35;
    h0[0][5] = (-(t0 * t1)) * 7.202530529256849;
    h0[0][6] = 0.0;
    h0[0][7] = t6 * 2.3489752681188767;
    h0[0][8] = t6 * 1.301807685332157;
    h0[1][0] = 0.0;
    h0[1][1] = 0.0;
    h0[1][2] = t100
        + (theta1_dot * (t99 - t101 - t102)
            + (theta0_dot * (t99 - (s0 * 37.0) - t101 - t102) - t103)) - t40;
    h0[1][3] = t1 * (t44 - t101 - t102) + (t100 - t103 - t40);
    h0[1][4] = t4 * t44 - t40;
    h0[1][5] = 7.202530529256849 * (-(t1 * t2));
    h0[1][6] = 0.0;
    h0[1][7] = 2.3489752681188767 * t9;
    h0[1][8] = 1.301807685332157 * t9;
    h0[2][0] = 0.0;
    h0[2][1] = 0.0;
    h0[2][2] = t119 + (theta1_dot * t118 + t120);
    h0[2][3] = t1 * (t117 - (t64 * t104) - (t64 * t105)) + (t119 + t120);
    h0[2][4] = t4
        * (t65 - t66 - (4.697950536237753 * (q21 * t64))
            - (2.603615370664314 * (q22 * t64))) + (t62 + t63);
    h0[2][5] = t1 * t11;
    h0[2][6] = t13;
    h0[2][7] = t4 * t17;
    h0[2][8] = t4 * t20;
    h0[3][0] = 0.0;
    h0[3][1] = 0.0;
    h0[3][2] = t116 + (theta0_dot * (-t118));
    h0[3][3] = t116;
    h0[3][4] = t4 * t65 + (t67 + t68);
    h0[3][5] = t1 * t10;
    h0[3][6] = t13;
    h0[3][7] = t4 * t21;
    h0[3][8] = t4 * t22;
    h0[4][0] = 0.0;
    h0[4][1] = 0.0;
    h0[4][2] = theta1_dot * t110
        + (theta0_dot * (t107 + t108 + (7.5 * t109))
            + (t15 * q21_dot + (t18 * q22_dot)));
    h0[4][3] = t23 + (t1 * t46);
    h0[4][4] = t23;
    h0[4][5] = 0.0;
    h0[4][6] = 0.0;
    h0[4][7] = t4 * t15;
    h0[4][8] = t4 * t18;
    h0[5][0] = 0.0;
    h0[5][1] = 0.0;
    h0[5][2] = theta0_dot * (-t11) - (theta1_dot * t10);
    h0[5][3] = 8.0 * (-(t1 * q11));
    h0[5][4] = 0.0;
    h0[5][5] = 0.0;
    h0[5][6] = 0.0;
    h0[5][7] = 0.0;
    h0[5][8] = 0.0;
    h0[6][0] = 0.0;
    h0[6][1] = 0.0;
    h0[6][2] = t24;
    h0[6][3] = t24;
    h0[6][4] = 0.0;
    h0[6][5] = 0.0;
    h0[6][6] = 0.0;
    h0[6][7] = 0.0;
    h0[6][8] = 0.0;
    h0[7][0] = 0.0;
    h0[7][1] = 0.0;
    h0[7][2] = theta1_dot * t47 + (theta0_dot * (-t17) - t48);
    h0[7][3] = t1 * t47 - t48;
    h0[7][4] = 3.0 * (-(t4 * q21));
    h0[7][5] = 0.0;
    h0[7][6] = 0.0;
    h0[7][7] = 0.0;
    h0[7][8] = 0.0;
    h0[8][0] = 0.0;
    h0[8][1] = 0.0;
    h0[8][2] = theta1_dot * t49 + (theta0_dot * (-t20) - t50);
    h0[8][3] = t1 * t49 - t50;
    h0[8][4] = 3.0 * (-(t4 * q22));
    h0[8][5] = 0.0;
    h0[8][6] = 0.0;
    h0[8][7] = 0.0;
    h0[8][8] = 0.0;
    ch[0][0] = 0.0;
    ch[0][1] = 0.0;
    ch[0][2] = t70 + (theta0_dot * (t69 - (c0 * 2.0) - t71) + (theta1_dot * (t69 - t71)))
        - t54;
    ch[0][3] = t1 * (t53 - t71) + (t70 - t54);
    ch[0][4] = t4 * t53 - t54;
    ch[0][5] = 0.0;
    ch[0][6] = 0.0;
    ch[0][7] = t6 * 2.0;
    ch[0][8] = t5 * 2.0;
    ch[1][0] = 0.0;
    ch[1][1] = 0.0;
    ch[1][2] = t73 + (theta0_dot * (t72 - (s0 * 2.0) - t74) + (theta1_dot * (t72 - t74)))
        - t56;
    ch[1][3] = t1 * (t55 - t74) + (t73 - t56);
    ch[1][4] = t4 * t55 - t56;
    ch[1][5] = 0.0;
    ch[1][6] = 0.0;
    ch[1][7] = t9 * 2.0;
    ch[1][8] = t8 * 2.0;
    ch[2][0] = 0.0;
    ch[2][1] = 0.0;
    ch[2][2] = t84 + (t83 + (theta1_dot * t112 + t114));
    ch[2][3] = t1 * (t77 - (s1 * 4.0) - t78 - t80) + (t84 + (t83 + t114));
    ch[2][4] = t4 * (t77 - t78 - t79 - t80 - t81 + t82) + (t83 + t84);
    ch[2][5] = 0.0;
    ch[2][6] = 0.0;
    ch[2][7] = t4 * t29;
    ch[2][8] = t4 * (-t29);
    ch[3][0] = 0.0;
    ch[3][1] = 0.0;
    ch[3][2] = t91 + (theta0_dot * (-t112));
    ch[3][3] = t91;
    ch[3][4] = t4 * t92 + (t89 + t90);
    ch[3][5] = 0.0;
    ch[3][6] = 0.0;
    ch[3][7] = t4 * t30;
    ch[3][8] = t4 * t31;
    ch[4][0] = 0.0;
    ch[4][1] = 0.0;
    ch[4][2] = theta1_dot * (-t86) + (t59 + (theta0_dot * (t85 + t111 + (5.0 * t109))));
    ch[4][3] = t59 + (t1 * (-t92));
    ch[4][4] = t59;
    ch[4][5] = 0.0;
    ch[4][6] = 0.0;
    ch[4][7] = t32;
    ch[4][8] = t33;
    ch[5][0] = 0.0;
    ch[5][1] = 0.0;
    ch[5][2] = 0.0;
    ch[5][3] = 0.0;
    ch[5][4] = 0.0;
    ch[5][5] = 0.0;
    ch[5][6] = 0.0;
    ch[5][7] = 0.0;
    ch[5][8] = 0.0;
    ch[6][0] = 0.0;
    ch[6][1] = 0.0;
    ch[6][2] = 0.0;
    ch[6][3] = 0.0;
    ch[6][4] = 0.0;
    ch[6][5] = 0.0;
    ch[6][6] = 0.0;
    ch[6][7] = 0.0;
    ch[6][8] = 0.0;
    ch[7][0] = 0.0;
    ch[7][1] = 0.0;
    ch[7][2] = t60 + (4.0 * (theta0_dot * t76) + (4.0 * (theta1_dot * t88)));
    ch[7][3] = t1 * t31 + t60;
    ch[7][4] = t33;
    ch[7][5] = 0.0;
    ch[7][6] = 0.0;
    ch[7][7] = 0.0;
    ch[7][8] = 0.0;
    ch[8][0] = 0.0;
    ch[8][1] = 0.0;
    ch[8][2] = t61 + (4.0 * (theta0_dot * t75) + (4.0 * (theta1_dot * t87)));
    ch[8][3] = t1 * t30 + t61;
    ch[8][4] = t32;
    ch[8][5] = 0.0;
    ch[8][6] = 0.0;
    ch[8][7] = 0.0;
    ch[8][8] = 0.0;
}

/// Coriolis and centrifugal forces split by payload mass: H·ζ̇ = h0v + m·chv, without forming H.
pub fn coriolis_forces(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0v: &mut [f64; DOF],
    chv: &mut [f64; DOF],
) {
    let q11 = zeta[5];
    let theta1_dot = zeta_dot[3];
    let t0 = theta1_dot * theta1_dot;
    let theta0_dot = zeta_dot[2];
    let s1 = trig.sin[1];
    let t1 = q11 * 8.0;
    let q12 = zeta[6];
    let t2 = theta0_dot * 8.0;
    let theta2_dot = zeta_dot[4];
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let c1 = trig.cos[1];
    let t3 = s0 * c1 + (s1 * c0);
    let t4 = c0 * c1 - (s1 * s0);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t5 = t4 * c2 - (t3 * s2);
    let q21_dot = zeta_dot[7];
    let q22_dot = zeta_dot[8];
    let t6 = q21_dot * 4.697950536237753 + (q22_dot * 2.603615370664314);
    let t7 = t5 * t6;
    let t8 = t3 * c2 + (t4 * s2);
    let q21 = zeta[7];
    let q22 = zeta[8];
    let t9 = q21 * 2.3489752681188767 + (q22 * 1.301807685332157);
    let t10 = t5 * 3.75 - (t8 * t9);
    let q11_dot = zeta_dot[5];
    let t11 = 4.697950536237753 * q21 + (2.603615370664314 * q22);
    let t12 = t5 * 7.5 - (t8 * t11);
    let t13 = q11 * t3;
    let t14 = t10 + (t4 * 19.0) - (t13 * 7.202530529256849);
    let t15 = theta2_dot * t12 + (t7 + (14.405061058513699 * (t4 * q11_dot)));
    let t16 = t6 * t8;
    let t17 = t5 * t9 + (t8 * 3.75);
    let t18 = t5 * t11 + (t8 * 7.5);
    let t19 = q11 * t4;
    let t20 = t17 + (t3 * 19.0) + (7.202530529256849 * t19);
    let t21 = theta2_dot * t18 + (t16 + (14.405061058513699 * (t3 * q11_dot)));
    let q12_dot = zeta_dot[6];
    let t22 = q12 * q12_dot;
    let t23 = s1 * c2 + (c1 * s2);
    let t24 = q22 * 6.0;
    let t25 = s2 * 5.207230741328628;
    let t26 = q22_dot * (t24 - (t23 * 5.207230741328628) - t25);
    let t27 = q21 * 6.0;
    let t28 = s2 * 9.395901072475507;
    let t29 = q21_dot * (t27 - (t23 * 9.395901072475507) - t28);
    let t30 = t29
        + (t26 + (q11_dot * (q11 * 16.0 - (s1 * 28.810122117027397)) + (16.0 * t22)));
    let t31 = c1 * c2 - (s1 * s2);
    let t32 = t11 * t31;
    let t33 = c2 * t11;
    let t34 = s2 + t23;
    let t35 = t32 + t33 + (7.5 * t34);
    let t36 = q21 * 9.395901072475507 + (q22 * 5.207230741328628);
    let t37 = t31 * t36;
    let t38 = c2 * t36;
    let t39 = t37 + t38 + (t34 * 15.0);
    let t40 = q11 * c1;
    let t41 = t32 + (s1 * 38.0 + (7.5 * t23) + (14.405061058513699 * t40));
    let t42 = t24 - t25;
    let t43 = q22_dot * t42;
    let t44 = t27 - t28;
    let t45 = q21_dot * t44;
    let t46 = t45 + (t43 + (16.0 * (t22 + (q11 * q11_dot))));
    let t47 = t33 + (s2 * 7.5);
    let t48 = t38 + (s2 * 15.0);
    let t49 = theta1_dot * t48;
    let t50 = 6.0 * (q21_dot * q21 + (q22_dot * q22));
    let t51 = theta2_dot * theta2_dot;
    let t52 = q21 * 3.0;
    let t53 = s2 * 4.697950536237753 - t52;
    let t54 = theta2_dot * t27;
    let t55 = q22 * 3.0;
    let t56 = s2 * 2.603615370664314 - t55;
    let t57 = theta2_dot * t24;
    let t58 = q21_dot - q22_dot;
    let t59 = q21 - q22;
    let t60 = t8 * t59;
    let t61 = t5 * 2.5 - (t60 * 2.0);
    let t62 = t5 * t58 * 4.0;
    let t63 = t5 * 5.0 - (t60 * 4.0);
    let t64 = t61 + (t4 * 2.0);
    let t65 = t62 + (theta2_dot * t63);
    let t66 = t5 * t59;
    let t67 = t8 * 2.5 + (2.0 * t66);
    let t68 = 4.0 * (t8 * t58);
    let t69 = t8 * 5.0 + (4.0 * t66);
    let t70 = t67 + (t3 * 2.0);
    let t71 = t68 + (theta2_dot * t69);
    let t72 = q21 - t34 - q22;
    let t73 = -t72;
    let t74 = q21_dot * t72 + (q22_dot * t73);
    let t75 = t31 * t59;
    let t76 = 4.0 * t75;
    let t77 = s1 * 4.0 + (t23 * 5.0) + t76;
    let t78 = 8.0 * t75;
    let t79 = 8.0 * (-t74);
    let t80 = c2 * t59;
    let t81 = 4.0 * t80;
    let t82 = t76 + t81 + (t34 * 5.0);
    let t83 = 8.0 * t80;
    let t84 = t78 + t83 + (t34 * 10.0);
    let t85 = t59 - s2;
    let t86 = -t85;
    let t87 = q21_dot * t85 + (q22_dot * t86);
    let t88 = 8.0 * t87;
    let t89 = t81 + (s2 * 5.0);
    let t90 = t83 + (s2 * 10.0);
    let t91 = theta1_dot * t90;
    let t92 = 8.0 * (q21_dot * t59 + (q22_dot * (-t59)));
    let t93 = t51 * t59;
    let t94 = theta1_dot * t86;
    let t95 = theta2_dot * t59;
    let t96 = theta1_dot * (4.0 * t94 + (8.0 * (-t95)));
    let t97 = theta0_dot * (4.0 * (theta0_dot * t73) + (8.0 * (t94 - t95)));
    h0v[0] = (-(theta2_dot * (t7 + (theta2_dot * t10))))
        - (theta1_dot * (theta1_dot * t14 + t15))
        - (theta0_dot
            * (theta0_dot * (t14 + (c0 * 37.0))
                + (t15
                    + (theta1_dot * (t12 + (t4 * 38.0) - (14.405061058513699 * t13))))));
    h0v[1] = (-(theta2_dot * (t16 + (theta2_dot * t17))))
        - (theta1_dot * (theta1_dot * t20 + t21))
        - (theta0_dot
            * (theta0_dot * (t20 + (s0 * 37.0))
                + (t21
                    + (theta1_dot * (t18 + (t3 * 38.0) + (14.405061058513699 * t19))))));
    h0v[2] = theta0_dot * t30
        - (theta2_dot * (theta0_dot * t39 + (theta2_dot * t35 - t26 - t29)))
        - (theta1_dot
            * (theta2_dot * t39
                + (theta0_dot
                    * (t37 + (s1 * 76.0 + (t23 * 15.0) + (28.810122117027397 * t40)))
                    + (theta1_dot * t41 - t30))));
    h0v[3] = theta0_dot * (t46 + (theta0_dot * t41) - (theta2_dot * t48))
        + (theta1_dot * t46 - (theta2_dot * (t49 + (theta2_dot * t47 - t43 - t45))));
    h0v[4] = theta0_dot * (t49 + (t50 + (theta0_dot * t35)))
        + (theta1_dot * (theta1_dot * t47 + t50) + (theta2_dot * t50));
    h0v[5] = theta0_dot
        * (theta0_dot * (s1 * 14.405061058513699 - t1) - (q11 * theta1_dot * 16.0))
        - (t0 * t1);
    h0v[6] = t0 * q12 * -8.0 - (theta0_dot * q12 * (t2 + (theta1_dot * 16.0)));
    h0v[7] = theta0_dot
        * (theta1_dot * (-t44) + (theta0_dot * (t53 + (4.697950536237753 * t23)) - t54))
        + (theta1_dot * (theta1_dot * t53 - t54) - (t51 * t52));
    h0v[8] = theta0_dot
        * (theta1_dot * (-t42) + (theta0_dot * (t56 + (2.603615370664314 * t23)) - t57))
        + (theta1_dot * (theta1_dot * t56 - t57) - (t51 * t55));
    chv[0] = (-(theta2_dot * (theta2_dot * t61 + t62)))
        - (theta1_dot * (theta1_dot * t64 + t65))
        - (theta0_dot
            * (theta0_dot * (t64 + (c0 * 2.0))
                + (t65 + (theta1_dot * (t63 + (t4 * 4.0))))));
    chv[1] = (-(theta2_dot * (theta2_dot * t67 + t68)))
        - (theta1_dot * (theta1_dot * t70 + t71))
        - (theta0_dot
            * (theta0_dot * (t70 + (s0 * 2.0))
                + (t71 + (theta1_dot * (t69 + (t3 * 4.0))))));
    chv[2] = t2 * t74
        - (theta1_dot
            * (theta0_dot * (s1 * 8.0 + (t23 * 10.0) + t78) + (theta1_dot * t77 + t79)))
        - (theta2_dot
            * (theta0_dot * t84 + (theta1_dot * t84 + (t79 + (theta2_dot * t82)))));
    chv[3] = theta0_dot * (theta0_dot * t77 + t88) + (theta1_dot * t88)
        - (theta2_dot
            * (theta0_dot * t90 + (t91 + (theta2_dot * t89 + (8.0 * (-t87))))));
    chv[4] = theta0_dot * (t92 + (t91 + (theta0_dot * t82)))
        + (theta1_dot * (theta1_dot * t89 + t92) + (theta2_dot * t92));
    chv[5] = 0.0;
    chv[6] = 0.0;
    chv[7] = t97 + (t96 + (4.0 * (-t93)));
    chv[8] = 4.0 * t93 - t96 - t97;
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
    let t1 = t0 * -7.202530529256849;
    let t2 = s0 * c1 + (c0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t3 = t0 * c2 - (t2 * s2);
    let t4 = t3 * -2.3489752681188767;
    let t5 = t3 * -1.301807685332157;
    let t6 = -7.202530529256849 * t2;
    let t7 = t2 * c2 + (t0 * s2);
    let t8 = -2.3489752681188767 * t7;
    let t9 = -1.301807685332157 * t7;
    let t10 = s1 * -14.405061058513699;
    let t11 = s1 * c2 + (c1 * s2);
    let t12 = t11 * -4.697950536237753;
    let t13 = t11 * -2.603615370664314;
    let t14 = (-t11) - s2;
    let t15 = t14 * 4.697950536237753;
    let t16 = t14 * 2.603615370664314;
    let t17 = s2 * -4.697950536237753;
    let t18 = s2 * -2.603615370664314;
    let q11 = zeta[5];
    let t19 = q11 * 16.0;
    let q12 = zeta[6];
    let t20 = 16.0 * q12;
    let q21 = zeta[7];
    let t21 = q21 * 6.0;
    let q22 = zeta[8];
    let t22 = 6.0 * q22;
    let t23 = t3 * -2.0;
    let t24 = t3 * 2.0;
    let t25 = t7 * -2.0;
    let t26 = t7 * 2.0;
    let t27 = t11 * -4.0;
    let t28 = t11 * 4.0;
    let t29 = t14 * 4.0;
    let t30 = 4.0 * (-t14);
    let t31 = s2 * -4.0;
    let t32 = s2 * 4.0;
    let t33 = t14 + q21 - q22;
    let t34 = q21 - q22;
    let t35 = t34 - s2;
    let t36 = 8.0 * t34;
    let t37 = q21 * 2.3489752681188767 + (q22 * 1.301807685332157);
    let t38 = t7 * t37 - (t3 * 3.75);
    let t39 = t7 * -3.75 - (t3 * t37);
    let t40 = c1 * c2 - (s1 * s2);
    let t41 = 4.697950536237753 * q21 + (2.603615370664314 * q22);
    let t42 = t40 * t41;
    let t43 = t11 * -7.5 - t42;
    let t44 = q21 * 9.395901072475507 + (q22 * 5.207230741328628);
    let t45 = c2 * t44;
    let t46 = c2 * t41;
    let t47 = s2 * -7.5 - t46;
    let t48 = t19 - (s1 * 14.405061058513699);
    let t49 = t21 - (s2 * 9.395901072475507);
    let t50 = t21 - (s2 * 4.697950536237753);
    let t51 = t22 - (s2 * 5.207230741328628);
    let t52 = t22 - (s2 * 2.603615370664314);
    let t53 = t26 * t34 - (t3 * 2.5);
    let t54 = t7 * -2.5 - (t24 * t34);
    let t55 = 4.0 * (t34 * t40);
    let t56 = t11 * -5.0 - t55;
    let t57 = c2 * t36;
    let t58 = 4.0 * (c2 * t34);
    let t59 = s2 * -5.0 - t58;
    let t60 = t40 * t44;
    let t61 = t14 * 7.5 - t42 - t46;
    let t62 = t11 * 4.697950536237753;
    let t63 = t49 - t62;
    let t64 = t50 - t62;
    let t65 = t11 * 2.603615370664314;
    let t66 = t51 - t65;
    let t67 = t52 - t65;
    let t68 = t53 - (t0 * 2.0);
    let t69 = t54 - (t2 * 2.0);
    let t70 = t36 * t40;
    let t71 = t56 - (s1 * 4.0);
    let t72 = t14 * 5.0 - t55 - t58;
    let t73 = q21 * 8.0 - (q22 * 8.0);
    let t74 = t73 - t32;
    let t75 = -t74;
    let t76 = t38 - (t0 * 19.0) + (t2 * q11 * 7.202530529256849);
    let t77 = t39 - (t2 * 19.0) - (7.202530529256849 * (t0 * q11));
    let t78 = c1 * q11;
    let t79 = t43 - (s1 * 38.0) - (14.405061058513699 * t78);
    let t80 = t43 - (s2 * 15.0) - t45;
    let t81 = t68 - (c0 * 2.0);
    let t82 = t69 - (s0 * 2.0);
    let t83 = t56 - (s2 * 10.0) - t57;
    let t84 = t73 - t28 - (s2 * 8.0);
    let t85 = t74 - t28;
    let t86 = -t84;
    let t87 = -t85;
    let t88 = t76 - (c0 * 37.0);
    let t89 = t77 - (s0 * 37.0);
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[2][0][2] = t88;
    dm0[2][0][3] = t76;
    dm0[2][0][4] = t38;
    dm0[2][0][5] = t1;
    dm0[2][0][7] = t4;
    dm0[2][0][8] = t5;
    dm0[2][1][2] = t89;
    dm0[2][1][3] = t77;
    dm0[2][1][4] = t39;
    dm0[2][1][5] = t6;
    dm0[2][1][7] = t8;
    dm0[2][1][8] = t9;
    dm0[2][2][0] = t88;
    dm0[2][2][1] = t89;
    dm0[2][3][0] = t76;
    dm0[2][3][1] = t77;
    dm0[2][4][0] = t38;
    dm0[2][4][1] = t39;
    dm0[2][5][0] = t1;
    dm0[2][5][1] = t6;
    dm0[2][7][0] = t4;
    dm0[2][7][1] = t8;
    dm0[2][8][0] = t5;
    dm0[2][8][1] = t9;
    dm0[3][0][2] = t76;
    dm0[3][0][3] = t76;
    dm0[3][0][4] = t38;
    dm0[3][0][5] = t1;
    dm0[3][0][7] = t4;
    dm0[3][0][8] = t5;
    dm0[3][1][2] = t77;
    dm0[3][1][3] = t77;
    dm0[3][1][4] = t39;
    dm0[3][1][5] = t6;
    dm0[3][1][7] = t8;
    dm0[3][1][8] = t9;
    dm0[3][2][0] = t76;
    dm0[3][2][1] = t77;
    dm0[3][2][2] = s1 * -76.0 - (t11 * 15.0) - (28.810122117027397 * t78) - t60;
    dm0[3][2][3] = t79;
    dm0[3][2][4] = t43;
    dm0[3][2][5] = t10;
    dm0[3][2][7] = t12;
    dm0[3][2][8] = t13;
    dm0[3][3][0] = t76;
    dm0[3][3][1] = t77;
    dm0[3][3][2] = t79;
    dm0[3][4][0] = t38;
    dm0[3][4][1] = t39;
    dm0[3][4][2] = t43;
    dm0[3][5][0] = t1;
    dm0[3][5][1] = t6;
    dm0[3][5][2] = t10;
    dm0[3][7][0] = t4;
    dm0[3][7][1] = t8;
    dm0[3][7][2] = t12;
    dm0[3][8][0] = t5;
    dm0[3][8][1] = t9;
    dm0[3][8][2] = t13;
    dm0[4][0][2] = t38;
    dm0[4][0][3] = t38;
    dm0[4][0][4] = t38;
    dm0[4][0][7] = t4;
    dm0[4][0][8] = t5;
    dm0[4][1][2] = t39;
    dm0[4][1][3] = t39;
    dm0[4][1][4] = t39;
    dm0[4][1][7] = t8;
    dm0[4][1][8] = t9;
    dm0[4][2][0] = t38;
    dm0[4][2][1] = t39;
    dm0[4][2][2] = t14 * 15.0 - t60 - t45;
    dm0[4][2][3] = t80;
    dm0[4][2][4] = t61;
    dm0[4][2][7] = t15;
    dm0[4][2][8] = t16;
    dm0[4][3][0] = t38;
    dm0[4][3][1] = t39;
    dm0[4][3][2] = t80;
    dm0[4][3][3] = s2 * -15.0 - t45;
    dm0[4][3][4] = t47;
    dm0[4][3][7] = t17;
    dm0[4][3][8] = t18;
    dm0[4][4][0] = t38;
    dm0[4][4][1] = t39;
    dm0[4][4][2] = t61;
    dm0[4][4][3] = t47;
    dm0[4][7][0] = t4;
    dm0[4][7][1] = t8;
    dm0[4][7][2] = t15;
    dm0[4][7][3] = t17;
    dm0[4][8][0] = t5;
    dm0[4][8][1] = t9;
    dm0[4][8][2] = t16;
    dm0[4][8][3] = t18;
    dm0[5][0][2] = t1;
    dm0[5][0][3] = t1;
    dm0[5][1][2] = t6;
    dm0[5][1][3] = t6;
    dm0[5][2][0] = t1;
    dm0[5][2][1] = t6;
    dm0[5][2][2] = t19 - (s1 * 28.810122117027397);
    dm0[5][2][3] = t48;
    dm0[5][3][0] = t1;
    dm0[5][3][1] = t6;
    dm0[5][3][2] = t48;
    dm0[5][3][3] = t19;
    dm0[6][2][2] = t20;
    dm0[6][2][3] = t20;
    dm0[6][3][2] = t20;
    dm0[6][3][3] = t20;
    dm0[7][0][2] = t4;
    dm0[7][0][3] = t4;
    dm0[7][0][4] = t4;
    dm0[7][1][2] = t8;
    dm0[7][1][3] = t8;
    dm0[7][1][4] = t8;
    dm0[7][2][0] = t4;
    dm0[7][2][1] = t8;
    dm0[7][2][2] = t49 - (t11 * 9.395901072475507);
    dm0[7][2][3] = t63;
    dm0[7][2][4] = t64;
    dm0[7][3][0] = t4;
    dm0[7][3][1] = t8;
    dm0[7][3][2] = t63;
    dm0[7][3][3] = t49;
    dm0[7][3][4] = t50;
    dm0[7][4][0] = t4;
    dm0[7][4][1] = t8;
    dm0[7][4][2] = t64;
    dm0[7][4][3] = t50;
    dm0[7][4][4] = t21;
    dm0[8][0][2] = t5;
    dm0[8][0][3] = t5;
    dm0[8][0][4] = t5;
    dm0[8][1][2] = t9;
    dm0[8][1][3] = t9;
    dm0[8][1][4] = t9;
    dm0[8][2][0] = t5;
    dm0[8][2][1] = t9;
    dm0[8][2][2] = t51 - (t11 * 5.207230741328628);
    dm0[8][2][3] = t66;
    dm0[8][2][4] = t67;
    dm0[8][3][0] = t5;
    dm0[8][3][1] = t9;
    dm0[8][3][2] = t66;
    dm0[8][3][3] = t51;
    dm0[8][3][4] = t52;
    dm0[8][4][0] = t5;
    dm0[8][4][1] = t9;
    dm0[8][4][2] = t67;
    dm0[8][4][3] = t52;
    dm0[8][4][4] = t22;
    dcm[2][0][2] = t81;
    dcm[2][0][3] = t68;
    dcm[2][0][4] = t53;
    dcm[2][0][7] = t23;
    dcm[2][0][8] = t24;
    dcm[2][1][2] = t82;
    dcm[2][1][3] = t69;
    dcm[2][1][4] = t54;
    dcm[2][1][7] = t25;
    dcm[2][1][8] = t26;
    dcm[2][2][0] = t81;
    dcm[2][2][1] = t82;
    dcm[2][3][0] = t68;
    dcm[2][3][1] = t69;
    dcm[2][4][0] = t53;
    dcm[2][4][1] = t54;
    dcm[2][7][0] = t23;
    dcm[2][7][1] = t25;
    dcm[2][8][0] = t24;
    dcm[2][8][1] = t26;
    dcm[3][0][2] = t68;
    dcm[3][0][3] = t68;
    dcm[3][0][4] = t53;
    dcm[3][0][7] = t23;
    dcm[3][0][8] = t24;
    dcm[3][1][2] = t69;
    dcm[3][1][3] = t69;
    dcm[3][1][4] = t54;
    dcm[3][1][7] = t25;
    dcm[3][1][8] = t26;
    dcm[3][2][0] = t68;
    dcm[3][2][1] = t69;
    dcm[3][2][2] = s1 * -8.0 - (t11 * 10.0) - t70;
    dcm[3][2][3] = t71;
    dcm[3][2][4] = t56;
    dcm[3][2][7] = t27;
    dcm[3][2][8] = t28;
    dcm[3][3][0] = t68;
    dcm[3][3][1] = t69;
    dcm[3][3][2] = t71;
    dcm[3][4][0] = t53;
    dcm[3][4][1] = t54;
    dcm[3][4][2] = t56;
    dcm[3][7][0] = t23;
    dcm[3][7][1] = t25;
    dcm[3][7][2] = t27;
    dcm[3][8][0] = t24;
    dcm[3][8][1] = t26;
    dcm[3][8][2] = t28;
    dcm[4][0][2] = t53;
    dcm[4][0][3] = t53;
    dcm[4][0][4] = t53;
    dcm[4][0][7] = t23;
    dcm[4][0][8] = t24;
    dcm[4][1][2] = t54;
    dcm[4][1][3] = t54;
    dcm[4][1][4] = t54;
    dcm[4][1][7] = t25;
    dcm[4][1][8] = t26;
    dcm[4][2][0] = t53;
    dcm[4][2][1] = t54;
    dcm[4][2][2] = t14 * 10.0 - t70 - t57;
    dcm[4][2][3] = t83;
    dcm[4][2][4] = t72;
    dcm[4][2][7] = t29;
    dcm[4][2][8] = t30;
    dcm[4][3][0] = t53;
    dcm[4][3][1] = t54;
    dcm[4][3][2] = t83;
    dcm[4][3][3] = s2 * -10.0 - t57;
    dcm[4][3][4] = t59;
    dcm[4][3][7] = t31;
    dcm[4][3][8] = t32;
    dcm[4][4][0] = t53;
    dcm[4][4][1] = t54;
    dcm[4][4][2] = t72;
    dcm[4][4][3] = t59;
    dcm[4][7][0] = t23;
    dcm[4][7][1] = t25;
    dcm[4][7][2] = t29;
    dcm[4][7][3] = t31;
    dcm[4][8][0] = t24;
    dcm[4][8][1] = t26;
    dcm[4][8][2] = t30;
    dcm[4][8][3] = t32;
    dcm[7][0][2] = t23;
    dcm[7][0][3] = t23;
    dcm[7][0][4] = t23;
    dcm[7][1][2] = t25;
    dcm[7][1][3] = t25;
    dcm[7][1][4] = t25;
    dcm[7][2][0] = t23;
    dcm[7][2][1] = t25;
    dcm[7][2][2] = t33 * 8.0;
    dcm[7][2][3] = t84;
    dcm[7][2][4] = t85;
    dcm[7][3][0] = t23;
    dcm[7][3][1] = t25;
    dcm[7][3][2] = t84;
    dcm[7][3][3] = 8.0 * t35;
    dcm[7][3][4] = t74;
    dcm[7][4][0] = t23;
    dcm[7][4][1] = t25;
    dcm[7][4][2] = t85;
    dcm[7][4][3] = t74;
    dcm[7][4][4] = t36;
    dcm[8][0][2] = t24;
    dcm[8][0][3] = t24;
    dcm[8][0][4] = t24;
    dcm[8][1][2] = t26;
    dcm[8][1][3] = t26;
    dcm[8][1][4] = t26;
    dcm[8][2][0] = t24;
    dcm[8][2][1] = t26;
    dcm[8][2][2] = 8.0 * (-t33);
    dcm[8][2][3] = t86;
    dcm[8][2][4] = t87;
    dcm[8][3][0] = t24;
    dcm[8][3][1] = t26;
    dcm[8][3][2] = t86;
    dcm[8][3][3] = 8.0 * (-t35);
    dcm[8][3][4] = t75;
    dcm[8][4][0] = t24;
    dcm[8][4][1] = t26;
    dcm[8][4][2] = t87;
    dcm[8][4][3] = t75;
    dcm[8][4][4] = 8.0 * (-t34);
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
    let t2 = t0 * c2 - (t1 * s2);
    let t3 = t1 * c2 + (t0 * s2);
    let q21 = zeta[7];
    let q22 = zeta[8];
    let t4 = q21 - q22;
    let y0 = zeta[1];
    [
        x0 + (c0 * 2.0) + (t0 * 2.0) + (t2 * 2.5) - (t3 * t4 * 2.0),
        y0 + (s0 * 2.0) + (t1 * 2.0) + (t3 * 2.5) + (2.0 * (t2 * t4)),
    ]
}

/// J_p = ∂r_p/∂ζ (2 × DOF, jp[axis][coordinate]); Cm = J_pᵀ J_p.
pub fn payload_jacobian(zeta: &[f64; DOF], trig: &Trig, jp: &mut [[f64; DOF]; 2]) {
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t0 * c2 + (t1 * s2);
    let t3 = t2 * 2.0;
    let t4 = t1 * c2 - (t0 * s2);
    let t5 = 2.0 * t4;
    let q21 = zeta[7];
    let q22 = zeta[8];
    let t6 = q21 - q22;
    let t7 = t2 * -2.5 - (t5 * t6);
    let t8 = t4 * 2.5 - (t3 * t6);
    let t9 = t7 - (t0 * 2.0);
    let t10 = t8 + (t1 * 2.0);
    jp[0][0] = 1.0;
    jp[0][1] = 0.0;
    jp[0][2] = t9 - (s0 * 2.0);
    jp[0][3] = t9;
    jp[0][4] = t7;
    jp[0][5] = 0.0;
    jp[0][6] = 0.0;
    jp[0][7] = t2 * -2.0;
    jp[0][8] = t3;
    jp[1][0] = 0.0;
    jp[1][1] = 1.0;
    jp[1][2] = t10 + (c0 * 2.0);
    jp[1][3] = t10;
    jp[1][4] = t8;
    jp[1][5] = 0.0;
    jp[1][6] = 0.0;
    jp[1][7] = t5;
    jp[1][8] = -2.0 * t4;
}

/// Mode shape φ of modal coordinate `mode` (0-based among the [`MODES`], ζ order: `ζ[MODE_START + mode]`) at `x` (m) from the root of its link [`MODE_LINK`], 0 ≤ x ≤ l ([`LINK_LENGTHS`]): the Euler–Bernoulli eigenfunction of the derivation, normalised to ∫₀ˡ φ² dx = l (docs/model.md §1.4), so the link deflects by u(x) = Σ φ(x) q over its modes. A `mode` ≥ [`MODES`] has no shape and gives 0.0.
pub fn mode_shape(mode: usize, x: f64) -> f64 {
    match mode {
        0 => pinned_pinned(modal::LINK1_MODE1_BETA, x),
        1 => pinned_pinned(modal::LINK1_MODE2_BETA, x),
        2 => {
            clamped_free(
                modal::LINK2_MODE1_BETA,
                modal::LINK2_MODE1_SIGMA,
                modal::LINK2_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        3 => {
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

/// φ(x) = √2 sin βx of a pinned-pinned link.
#[inline]
fn pinned_pinned(beta: f64, x: f64) -> f64 {
    let (s, _) = sin_cos(beta * x);
    core::f64::consts::SQRT_2 * s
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
    pub const LINK1_MODE1_BETA: f64 = 1.5707963267948966;
    /// Link 1, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE1_SIGMA: f64 = 0.0;
    /// Link 1, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE1_ONE_MINUS_SIGMA: f64 = 1.0;
    /// Link 1, mode 1: tip deflection φ(l).
    pub const LINK1_MODE1_TIP: f64 = 0.0;
    /// Link 1, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE1_INTEGRAL: f64 = 1.8006326323142123;
    /// Link 1, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE1_FIRST_MOMENT: f64 = 1.8006326323142123;
    /// Link 1, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK1_MODE1_STIFFNESS: f64 = 608.8068189625152;
    /// Link 1, mode 2: wavenumber β (1/m).
    pub const LINK1_MODE2_BETA: f64 = 3.141592653589793;
    /// Link 1, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE2_SIGMA: f64 = 0.0;
    /// Link 1, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE2_ONE_MINUS_SIGMA: f64 = 1.0;
    /// Link 1, mode 2: tip deflection φ(l).
    pub const LINK1_MODE2_TIP: f64 = 0.0;
    /// Link 1, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE2_INTEGRAL: f64 = 0.0;
    /// Link 1, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE2_FIRST_MOMENT: f64 = -0.9003163161571062;
    /// Link 1, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK1_MODE2_STIFFNESS: f64 = 9740.909103400243;
    /// Link 2, mode 1: wavenumber β (1/m).
    pub const LINK2_MODE1_BETA: f64 = 0.7500416274847844;
    /// Link 2, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 2, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 2, mode 1: tip deflection φ(l).
    pub const LINK2_MODE1_TIP: f64 = 2.0;
    /// Link 2, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE1_INTEGRAL: f64 = 1.9574793900990641;
    /// Link 2, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE1_FIRST_MOMENT: f64 = 3.555160898186942;
    /// Link 2, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE1_STIFFNESS: f64 = 39.559562778643794;
    /// Link 2, mode 2: wavenumber β (1/m).
    pub const LINK2_MODE2_BETA: f64 = 1.87763645318967;
    /// Link 2, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE2_SIGMA: f64 = 1.0184673187592195;
    /// Link 2, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE2_ONE_MINUS_SIGMA: f64 = -0.018467318759219403;
    /// Link 2, mode 2: tip deflection φ(l).
    pub const LINK2_MODE2_TIP: f64 = -2.0;
    /// Link 2, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE2_INTEGRAL: f64 = 1.0848397377767975;
    /// Link 2, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE2_FIRST_MOMENT: f64 = 0.567292418039917;
    /// Link 2, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE2_STIFFNESS: f64 = 1553.660219242788;
}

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
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [50.0, 50.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [5.0, 2.5];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [2, 2];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = ["pinned-pinned", "clamped-free"];
}
