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

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi ∫(φij″)² dx: EIi βij⁴ li, plus the tip terms on a tip-loaded link (K stays diagonal there too).
pub const STIFFNESS: [f64; DOF] = [
    0.0,
    0.0,
    316.1549577092544,
    370.87090104978563,
    14565.564555401135,
];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Number of tip-tangent links with modes: each turns the frames outboard of it by its tip slope w′(l) = Σj φ′j(l) qj, whose sine and cosine are inputs in [`Trig`].
pub const TIP_SLOPES: usize = 1;

/// The link (1-based) of each tip slope of [`Trig`].
pub const TIP_SLOPE_LINKS: [usize; TIP_SLOPES] = [1];

/// Sines and cosines of the joint angles theta1, theta2 and of the tip slopes of [`TIP_SLOPE_LINKS`], the only transcendental inputs.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Trig {
    /// Sines, in [`ANGLE_INDICES`] order.
    pub sin: [f64; ANGLES],
    /// Cosines, in [`ANGLE_INDICES`] order.
    pub cos: [f64; ANGLES],
    /// Sines of the tip slopes, in [`TIP_SLOPE_LINKS`] order.
    pub tip_sin: [f64; TIP_SLOPES],
    /// Cosines of the tip slopes, in [`TIP_SLOPE_LINKS`] order.
    pub tip_cos: [f64; TIP_SLOPES],
}

impl Trig {
    /// Evaluates the sines and cosines at ζ (angles within ±[`SIN_COS_MAX_ABS`]).
    pub fn new(zeta: &[f64; DOF]) -> Trig {
        let (s0, c0) = sin_cos(zeta[0]);
        let (s1, c1) = sin_cos(zeta[1]);
        let slope1 = modal::LINK1_MODE1_SLOPE * zeta[2];
        let (s_tip1, c_tip1) = sin_cos(slope1);
        Trig {
            sin: [s0, s1],
            cos: [c0, c1],
            tip_sin: [s_tip1],
            tip_cos: [c_tip1],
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
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t0 = c_tip1 * c2 - (s_tip1 * s2);
    let t1 = 2.457511944961962 + (t0 * 2.473170373754978);
    let t2 = 0.39214199681663586 + (t0 * 1.3706369085224004);
    let t3 = 5.760433014005175 + (t0 * 4.211488145186918);
    let t4 = t0 * -4.211488145186918 - 5.760433014005175;
    let q11 = zeta[2];
    let t5 = s_tip1 * c2 + (c_tip1 * s2);
    let t6 = q11 * t5;
    let t7 = 0.853238615564866 + (t0 * 1.4093851608713261 + (2.473170373754978 * t6));
    let t8 = 0.1361501803295802 + (t0 * 0.7810846111992943 + (1.3706369085224004 * t6));
    let q21 = zeta[3];
    let t9 = q21 * q21;
    let q22 = zeta[4];
    let t10 = q22 * q22;
    let t11 = 1.5 * t9;
    let t12 = 1.5 * t10;
    let t13 = 0.5 + (t11 + t12);
    let t14 = 2.0 + (t0 * 2.4 + (4.211488145186918 * t6));
    let t15 = -t14;
    let t16 = q21 * (4.0 * q21 - (q22 * 8.0));
    let t17 = 4.0 * t10;
    let t18 = 1.0 + (t16 + t17);
    let t19 = 2.473170373754978 * q21 + (1.3706369085224004 * q22);
    let t20 = t0 * (q11 * t19 + 0.8999999999999999)
        + (t13
            + (t5
                * (q11 * 1.5793080544450941 - (1.4093851608713261 * q21)
                    - (0.7810846111992943 * q22))));
    let t21 = t9 * 4.3203247605038815;
    let t22 = t10 * 4.3203247605038815;
    let t23 = 9.383985364819285
        + (t0
            * (q11 * (q21 * 7.123266135118846 + (q22 * 3.9477310490332123))
                + 4.171502910747423)
            + (t5
                * (q11 * 4.548749128054901 - (q21 * 6.532504778821069)
                    - (q22 * 3.620329699064306)) + (t21 + t22)));
    let t24 = 1.4401082535012937
        + (t22 + (t21 + (t0 * 1.5793080544450941)) - (t5 * t19));
    let t25 = q21 - q22;
    let t26 = q11 * t25;
    let t27 = t0 * (1.2 + (4.211488145186918 * t26))
        + (t18 + (t5 * (q11 * 2.105744072593459 - (q21 * 2.4) + (q22 * 2.4))));
    let t28 = q21 * (q21 * 11.52086602801035 - (q22 * 23.0417320560207));
    let t29 = t10 * 11.52086602801035;
    let t30 = 5.4071093941147375
        + (t0 * (5.5620038809965635 + (t26 * 12.129997674813069))
            + (t5
                * (q11 * 6.0649988374065344 - (q21 * 11.124007761993127)
                    + (q22 * 11.124007761993127)) + (t28 + t29)));
    let t31 = t5 * t25;
    let t32 = 2.8802165070025874
        + (t28 + (t29 + (t0 * 2.105744072593459)) - (4.211488145186918 * t31));
    let t33 = q11 * q11;
    m0[0][0] = 5.252
        + (t0
            * (q11 * (q21 * 4.946340747509956 + (q22 * 2.7412738170448008))
                + 1.7999999999999998)
            + (t5
                * (q11 * 3.1586161088901883 - (q21 * 2.8187703217426523)
                    - (q22 * 1.5621692223985886))
                + (t12 + (t11 + (t33 * 13.485395248156214)))));
    m0[0][1] = t20;
    m0[0][2] = t23;
    m0[0][3] = t7;
    m0[0][4] = t8;
    m0[1][0] = t20;
    m0[1][1] = t13;
    m0[1][2] = t24;
    m0[1][3] = 0.853238615564866;
    m0[1][4] = 0.1361501803295802;
    m0[2][0] = t23;
    m0[2][1] = t24;
    m0[2][2] = 17.633218811761306
        + (t0 * 9.097498256109802 + (t9 * 12.443470690815278)
            + (t10 * 12.443470690815278)
            - (t5 * (q21 * 14.246532270237692 + (q22 * 7.8954620980664245))));
    m0[2][3] = t1;
    m0[2][4] = t2;
    m0[3][0] = t7;
    m0[3][1] = 0.853238615564866;
    m0[3][2] = t1;
    m0[3][3] = 1.5;
    m0[3][4] = 0.0;
    m0[4][0] = t8;
    m0[4][1] = 0.1361501803295802;
    m0[4][2] = t2;
    m0[4][3] = 0.0;
    m0[4][4] = 1.5;
    cm[0][0] = 2.44
        + (t0 * (2.4 + (t26 * 8.422976290373835))
            + (t5 * (4.211488145186918 * q11 - (q21 * 4.8) + (q22 * 4.8))
                + (t16 + (t17 + (t33 * 4.434158099262486)))));
    cm[0][1] = t27;
    cm[0][2] = t30;
    cm[0][3] = t14;
    cm[0][4] = t15;
    cm[1][0] = t27;
    cm[1][1] = t18;
    cm[1][2] = t32;
    cm[1][3] = 2.0;
    cm[1][4] = -2.0;
    cm[2][0] = t30;
    cm[2][1] = t32;
    cm[2][2] = 12.729805226472672
        + (q21 * (q21 * 33.182588508840745 - (q22 * 66.36517701768149))
            + (t0 * 12.129997674813069 + (t10 * 33.182588508840745)
                - (t31 * 24.259995349626138)));
    cm[2][3] = t3;
    cm[2][4] = t4;
    cm[3][0] = t14;
    cm[3][1] = 2.0;
    cm[3][2] = t3;
    cm[3][3] = 4.0;
    cm[3][4] = -4.0;
    cm[4][0] = t15;
    cm[4][1] = -2.0;
    cm[4][2] = t4;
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
    let q21 = zeta[3];
    let q21_dot = zeta_dot[3];
    let q22 = zeta[4];
    let q22_dot = zeta_dot[4];
    let theta1_dot = zeta_dot[0];
    let theta2_dot = zeta_dot[1];
    let q11_dot = zeta_dot[2];
    let t0 = 1.5 * theta1_dot + (1.5 * theta2_dot) + (q11_dot * 4.3203247605038815);
    let t1 = q21 * t0;
    let t2 = q22 * t0;
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t3 = s_tip1 * c2 + (c_tip1 * s2);
    let q11 = zeta[2];
    let t4 = c_tip1 * c2 - (s_tip1 * s2);
    let t5 = q11 * t4;
    let t6 = q21 * 4.3203247605038815;
    let t7 = t6 - (t3 * 4.059334405066091) + (t5 * 7.123266135118847);
    let t8 = q21 * 1.5;
    let t9 = t8 - (t3 * 1.4093851608713261) + (t5 * 2.473170373754978);
    let t10 = theta1_dot + theta2_dot;
    let t11 = q22 * 4.3203247605038815;
    let t12 = t11 - (t3 * 2.2496927905419053) + (t5 * 3.9477310490332123);
    let t13 = q22 * 1.5;
    let t14 = t13 - (t3 * 0.7810846111992943) + (t5 * 1.3706369085224004);
    let t15 = q21 * 11.52086602801035 - (q22 * 11.52086602801035);
    let t16 = t15 - (t3 * 6.912519616806209) + (t5 * 12.129997674813069);
    let t17 = q21 * 4.0 - (q22 * 4.0);
    let t18 = t17 - (t3 * 2.4) + (t5 * 4.211488145186918);
    let t19 = -t16;
    let t20 = -t18;
    let t21 = q21 - q22;
    let t22 = q21_dot * t21;
    let t23 = -t21;
    let t24 = q22_dot * t23;
    let t25 = 4.0 * t22 + (4.0 * t24);
    let t26 = q11_dot * t21;
    let t27 = t10 * t17 + (11.52086602801035 * t26);
    let t28 = q11_dot * t23;
    let t29 = t10 * (-t17) + (11.52086602801035 * t28);
    let t30 = q21 * 33.182588508840745 - (q22 * 33.182588508840745)
        - (t3 * 12.129997674813069);
    let t31 = t3 * 4.211488145186918;
    let t32 = t15 - t31;
    let t33 = -t30;
    let t34 = -t32;
    let t35 = t6 - (t3 * 2.4731703737549786) - (t5 * 4.440892098500626e-16);
    let t36 = t3 * 2.473170373754978;
    let t37 = t6 - t36;
    let t38 = q21 * 12.443470690815278 - (t3 * 7.123266135118847);
    let t39 = t11 - (t3 * 1.3706369085224006) - (t5 * 2.220446049250313e-16);
    let t40 = t3 * 1.3706369085224004;
    let t41 = t11 - t40;
    let t42 = q22 * 12.443470690815278 - (t3 * 3.9477310490332123);
    let t43 = -t35;
    let t44 = -t39;
    let t45 = t4 * t21;
    let t46 = t3 * 2.105744072593459;
    let t47 = t46 + (4.211488145186918 * t45);
    let t48 = theta2_dot * t23;
    let t49 = theta2_dot * t21;
    let t50 = q21 * 2.473170373754978 + (q22 * 1.3706369085224004);
    let t51 = q11 * 1.5793080544450941;
    let t52 = q21 * 1.4093851608713261;
    let t53 = q22 * 0.7810846111992943;
    let t54 = t4 * (t51 - t52 - t53) - (t3 * (q11 * t50 + 0.8999999999999999));
    let t55 = q21 * 7.123266135118847;
    let t56 = q11 * 4.548749128054901;
    let t57 = t4 * (t56 - (q21 * 1.5861640313111125) - (q22 * 0.8790558820195049))
        + (q11 * 13.485395248156214
            - (t3 * (q11 * (t55 + (q22 * 3.9477310490332127)) + 1.0128868018572341)));
    let t58 = q21_dot * t9 + (q22_dot * t14);
    let t59 = t55 + (q22 * 3.9477310490332123);
    let t60 = t4 * (t56 - (q21 * 4.059334405066091) - (q22 * 2.2496927905419053))
        - (t3 * (q11 * t59 + 2.5921948563023283));
    let t61 = q21 * q11;
    let t62 = q22 * q11;
    let t63 = t4 * (q21 * 2.4731703737549786 + (q22 * 1.3706369085224006))
        + (t3
            * (1.5793080544450944
                - (q11
                    * (q21 * 4.440892098500626e-16 + (q22 * 2.220446049250313e-16)))));
    let t64 = -t63;
    let t65 = t3 * -4.548749128054901 - (t4 * t59);
    let t66 = q21 * 20.516548706141823 + (q22 * 11.370320132632099);
    let t67 = q11 * t21;
    let t68 = q11 * 2.105744072593459;
    let t69 = q21 * 2.4;
    let t70 = q22 * 2.4;
    let t71 = t4 * (t68 - t69 + t70) - (t3 * (1.2 + (4.211488145186918 * t67)));
    let t72 = 12.129997674813069 * t67;
    let t73 = q11 * 6.0649988374065344;
    let t74 = t4 * (t73 - (q21 * 2.7010314716192916) + (q22 * 2.7010314716192916))
        + (q11 * 4.434158099262486 - (t3 * (1.3505157358096458 + t72)));
    let t75 = q21_dot * t18 + (q22_dot * t20);
    let t76 = t4 * (t73 - (q21 * 6.912519616806209) + (q22 * 6.912519616806209))
        - (t3 * (t72 + 3.4562598084031046));
    let t77 = q21_dot * t32 + (q22_dot * t34);
    let t78 = t3 * -6.0649988374065344 - (12.129997674813069 * t45);
    h0[0][0] = q11_dot * t57 + (theta2_dot * t54 + t58);
    h0[0][1] = t10
        * (t4 * t51 - (t3 * 0.8999999999999999) - (t36 * t61) - (t4 * t52) - (t40 * t62)
            - (t4 * t53)) + (t58 + (q11_dot * t60));
    h0[0][2] = q11_dot
        * (t4
            * (q11 * 13.10138232483735 - (q21 * 11.691761960914882)
                - (q22 * 6.479602311003511)) - (t3 * (q11 * t66 + 7.466082414489167)))
        + (theta2_dot * t60 + (theta1_dot * t57 + (q21_dot * t7 + (q22_dot * t12))));
    h0[0][3] = q11_dot * t7 + (t9 * t10);
    h0[0][4] = q11_dot * t12 + (t10 * t14);
    h0[1][0] = q11_dot * t63 + (theta1_dot * (-t54) + (q21_dot * t8 + (q22_dot * t13)));
    h0[1][1] = (q21 * q21_dot + (q22 * q22_dot)) * 1.5;
    h0[1][2] = theta1_dot * t63 + (q21_dot * t6 + (q22_dot * t11))
        - (q11_dot * t4 * (q21 * 8.881784197001252e-16 + (q22 * 4.440892098500626e-16)));
    h0[1][3] = t1;
    h0[1][4] = t2;
    h0[2][0] = theta2_dot * t64
        + (theta1_dot * (-t57) + (q21_dot * t35 + (q22_dot * t39)));
    h0[2][1] = q11_dot * t65
        + (theta2_dot * (t3 * -1.5793080544450941 - (t4 * t50))
            + (theta1_dot * t64 + (q21_dot * t37 + (q22_dot * t41))));
    h0[2][2] = q11_dot * (t3 * -13.10138232483735 - (t4 * t66))
        + (theta2_dot * t65 + (q21_dot * t38 + (q22_dot * t42)));
    h0[2][3] = q11_dot * t38 + (theta1_dot * t35 + (theta2_dot * t37));
    h0[2][4] = q11_dot * t42 + (theta1_dot * t39 + (theta2_dot * t41));
    h0[3][0] = q11_dot * t43 + (theta1_dot * (-t9) - (theta2_dot * t8));
    h0[3][1] = -t1;
    h0[3][2] = q11_dot * (q21 * -12.443470690815278 - (t3 * 8.881784197001252e-16))
        + (theta1_dot * t43 - (theta2_dot * t6));
    h0[3][3] = 0.0;
    h0[3][4] = 0.0;
    h0[4][0] = q11_dot * t44 + (theta1_dot * (-t14) - (theta2_dot * t13));
    h0[4][1] = -t2;
    h0[4][2] = q11_dot * (q22 * -12.443470690815278 - (t3 * 4.440892098500626e-16))
        + (theta1_dot * t44 - (theta2_dot * t11));
    h0[4][3] = 0.0;
    h0[4][4] = 0.0;
    ch[0][0] = q11_dot * t74 + (theta2_dot * t71 + t75);
    ch[0][1] = t10
        * (t4 * t68 - (t3 * 1.2) - (t31 * t61) - (t4 * t69) + (t31 * t62) + (t4 * t70))
        + (t75 + (q11_dot * t76));
    ch[0][2] = q11_dot
        * (t4
            * (q11 * 17.468509766449802 - (q21 * 19.909553105304447)
                + (q22 * 19.909553105304447))
            - (t3 * (9.954776552652223 + (t67 * 34.937019532899605))))
        + (theta2_dot * t76 + (theta1_dot * t74 + (q21_dot * t16 + (q22_dot * t19))));
    ch[0][3] = q11_dot * t16 + (t10 * t18);
    ch[0][4] = q11_dot * t19 + (t10 * t20);
    ch[1][0] = q11_dot * t47 + (t25 + (theta1_dot * (-t71)));
    ch[1][1] = t25;
    ch[1][2] = theta1_dot * t47 + (11.52086602801035 * t22 + (11.52086602801035 * t24));
    ch[1][3] = t27;
    ch[1][4] = t29;
    ch[2][0] = theta2_dot * (-t47) + (theta1_dot * (-t74) + t77);
    ch[2][1] = t10
        * (4.211488145186918 * (q22 * t4) - t46 - (4.211488145186918 * (q21 * t4)))
        + (t77 + (q11_dot * t78));
    ch[2][2] = q11_dot * (t3 * -17.468509766449802 - (t45 * 34.937019532899605))
        + (theta2_dot * t78 + (q21_dot * t30 + (q22_dot * t33)));
    ch[2][3] = q11_dot * t30 + (t10 * t32);
    ch[2][4] = q11_dot * t33 + (t10 * t34);
    ch[3][0] = theta1_dot * t20 + (q11_dot * t34) + (4.0 * t48);
    ch[3][1] = t29;
    ch[3][2] = theta1_dot * t34 + (t28 * 33.182588508840745) + (11.52086602801035 * t48);
    ch[3][3] = 0.0;
    ch[3][4] = 0.0;
    ch[4][0] = theta1_dot * t18 + (q11_dot * t32) + (4.0 * t49);
    ch[4][1] = t27;
    ch[4][2] = theta1_dot * t32 + (t26 * 33.182588508840745) + (11.52086602801035 * t49);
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
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t0 = s_tip1 * c2 + (c_tip1 * s2);
    let q11 = zeta[2];
    let t1 = c_tip1 * c2 - (s_tip1 * s2);
    let t2 = q11 * t1;
    let t3 = q22 * 3.0;
    let q21_dot = zeta_dot[3];
    let q21 = zeta[3];
    let t4 = 3.0 * q21;
    let t5 = q22_dot * (t3 - (t0 * 1.5621692223985886) + (t2 * 2.7412738170448008))
        + (q21_dot * (t4 - (t0 * 2.8187703217426523) + (t2 * 4.946340747509956)));
    let theta2_dot = zeta_dot[1];
    let t6 = q21 * 2.473170373754978 + (q22 * 1.3706369085224004);
    let t7 = t0 * (q11 * t6 + 0.8999999999999999)
        - (t1
            * (q11 * 1.5793080544450941 - (q21 * 1.4093851608713261)
                - (q22 * 0.7810846111992943)));
    let q11_dot = zeta_dot[2];
    let t8 = q22 * 8.640649521007763;
    let t9 = q21 * 8.640649521007763;
    let t10 = q21 * 20.516548706141823 + (q22 * 11.370320132632099);
    let t11 = q21 * 14.246532270237694;
    let t12 = t11 + (q22 * 7.8954620980664245);
    let t13 = q11 * 9.097498256109802;
    let t14 = q21_dot * q21 + (q22_dot * q22);
    let t15 = q21 * 8.881784197001252e-16 + (q22 * 4.440892098500626e-16);
    let t16 = t1 * (q21 * 4.946340747509957 + (q22 * 2.741273817044801))
        + (t0 * (3.1586161088901887 - (q11 * t15)));
    let t17 = 3.0 * t14;
    let t18 = t8 - (t0 * 2.741273817044801) - (t2 * 4.440892098500626e-16);
    let t19 = t9 - (t0 * 4.946340747509957) - (t2 * 8.881784197001252e-16);
    let t20 = theta2_dot * theta2_dot;
    let t21 = q21 * 1.5;
    let t22 = q22 * 1.5;
    let t23 = q22 * 8.0 - (q21 * 8.0) + (t0 * 4.8) - (t2 * 8.422976290373835);
    let t24 = q22_dot * t23 + (q21_dot * (-t23));
    let t25 = q21 - q22;
    let t26 = q11 * t25;
    let t27 = t0 * (1.2 + (t26 * 4.211488145186918))
        - (t1 * (q11 * 2.105744072593459 - (q21 * 2.4) + (q22 * 2.4)));
    let t28 = q11 * 4.211488145186918;
    let t29 = q22 * 23.0417320560207 - (q21 * 23.0417320560207);
    let t30 = t29 + (t0 * 13.825039233612419) - (t2 * 24.259995349626138);
    let t31 = t26 * 24.259995349626138;
    let t32 = q11 * 12.129997674813069;
    let t33 = q21_dot * t25 + (q22_dot * (-t25));
    let t34 = t1 * t25;
    let t35 = t0 * 4.211488145186918 + (8.422976290373835 * t34);
    let t36 = 8.0 * t33;
    let t37 = q22 * 66.36517701768149 - (q21 * 66.36517701768149)
        + (t0 * 24.259995349626138);
    let t38 = t29 + (t0 * 8.422976290373835);
    let t39 = q22_dot * t38;
    let t40 = q21_dot * (-t38);
    let t41 = t25 * (q11_dot * q11_dot);
    let t42 = theta2_dot * t25;
    let t43 = theta2_dot * (23.0417320560207 * (q11_dot * t25) + (t42 * 4.0));
    let t44 = theta1_dot
        * (q11_dot * t38
            + (theta1_dot * (q22 * 4.0 - (q21 * 4.0) + (t0 * 2.4) - (t1 * t28))
                + (8.0 * (-t42))));
    h0v[0] = q11_dot
        * (theta1_dot
            * (t1 * (t13 - (q21 * 3.172328062622225) - (q22 * 1.7581117640390098))
                + (q11 * 26.97079049631243
                    - (t0
                        * (q11 * (t11 + (q22 * 7.895462098066425))
                            + 2.0257736037144682))))
            + (q22_dot * (t8 - (t0 * 4.499385581083811) + (t2 * 7.8954620980664245))
                + (q21_dot * (t9 - (t0 * 8.118668810132181) + (t2 * 14.246532270237694)))
                - (q11_dot
                    * (t0 * (q11 * t10 + 7.466082414489167)
                        - (t1
                            * (q11 * 13.10138232483735 - (q21 * 11.691761960914882)
                                - (q22 * 6.479602311003511)))))
                - (theta2_dot
                    * (t0 * (q11 * t12 + 5.1843897126046565)
                        - (t1
                            * (t13 - (q21 * 8.118668810132181)
                                - (q22 * 4.499385581083811)))))))
        + (theta1_dot * t5
            - (theta2_dot
                * (theta1_dot
                    * (t0
                        * (q11 * (q21 * 4.946340747509956 + (q22 * 2.7412738170448008))
                            + 1.7999999999999998)
                        - (t1
                            * (q11 * 3.1586161088901883 - (q21 * 2.8187703217426523)
                                - (q22 * 1.5621692223985886)))) + (theta2_dot * t7 - t5))));
    h0v[1] = theta1_dot * (q11_dot * t16 + (theta1_dot * t7 + t17))
        + (q11_dot * (8.640649521007763 * t14 - (t1 * q11_dot * t15))
            + (theta2_dot * t17));
    h0v[2] = theta1_dot
        * (q21_dot * t19
            + (theta1_dot
                * (t0
                    * (q11 * (q21 * 7.123266135118847 + (q22 * 3.9477310490332127))
                        + 1.0128868018572341) - (q11 * 13.485395248156214)
                    - (t1
                        * (q11 * 4.548749128054901 - (q21 * 1.5861640313111125)
                            - (q22 * 0.8790558820195049)))) + (q22_dot * t18))
            - (theta2_dot * t16))
        + (q11_dot
            * (q22_dot * (q22 * 24.886941381630557 - (t0 * 7.8954620980664245))
                + (q21_dot * (q21 * 24.886941381630557 - (t0 * 14.246532270237694)))
                - (q11_dot * (t1 * t10 + (t0 * 13.10138232483735))))
            + (theta2_dot
                * (q22_dot * (t8 - (t0 * 2.7412738170448008))
                    + (q21_dot * (t9 - (t0 * 4.946340747509956)))
                    - (q11_dot * (t1 * t12 + (t0 * 9.097498256109802)))
                    - (theta2_dot * (t1 * t6 + (t0 * 1.5793080544450941))))));
    h0v[3] = theta1_dot
        * (q11_dot * (-t19)
            + (theta1_dot * (t0 * 1.4093851608713261 - t21 - (t2 * 2.473170373754978))
                - (t4 * theta2_dot))) - (t20 * t21)
        - (q11_dot
            * (q11_dot * (q21 * 12.443470690815278 + (t0 * 8.881784197001252e-16))
                + (theta2_dot * t9)));
    h0v[4] = theta1_dot
        * (q11_dot * (-t18)
            + (theta1_dot * (t0 * 0.7810846111992943 - t22 - (t2 * 1.3706369085224004))
                - (t3 * theta2_dot))) - (t20 * t22)
        - (q11_dot
            * (q11_dot * (q22 * 12.443470690815278 + (t0 * 4.440892098500626e-16))
                + (theta2_dot * t8)));
    chv[0] = q11_dot
        * (theta1_dot
            * (t1 * (t32 - (q21 * 5.402062943238583) + (q22 * 5.402062943238583))
                + (q11 * 8.868316198524973 - (t0 * (t31 + 2.7010314716192916))))
            + (q22_dot * t30 + (q21_dot * (-t30))
                - (q11_dot
                    * (t0 * (9.954776552652223 + (t26 * 34.937019532899605))
                        - (t1
                            * (q11 * 17.468509766449802 - (q21 * 19.909553105304447)
                                + (q22 * 19.909553105304447)))))
                - (theta2_dot
                    * (t0 * (6.912519616806209 + t31)
                        - (t1
                            * (t32 - (q21 * 13.825039233612419)
                                + (q22 * 13.825039233612419)))))))
        + (theta1_dot * t24
            - (theta2_dot
                * (theta1_dot
                    * (t0 * (2.4 + (8.422976290373835 * t26))
                        - (t1 * (t28 - (q21 * 4.8) + (q22 * 4.8))))
                    + (theta2_dot * t27 - t24))));
    chv[1] = theta1_dot * (q11_dot * t35 + (theta1_dot * t27 + t36))
        + (23.0417320560207 * (q11_dot * t33) + (theta2_dot * t36));
    chv[2] = theta1_dot
        * (t40
            + (t39
                + (theta1_dot
                    * (t0 * (1.3505157358096458 + (t25 * t32))
                        - (q11 * 4.434158099262486)
                        - (t1
                            * (q11 * 6.0649988374065344 - (q21 * 2.7010314716192916)
                                + (q22 * 2.7010314716192916)))))) - (theta2_dot * t35))
        + (q11_dot
            * (q22_dot * t37 + (q21_dot * (-t37))
                - (q11_dot * (t0 * 17.468509766449802 + (34.937019532899605 * t34))))
            + (theta2_dot
                * (t39 + t40
                    - (q11_dot * (t0 * 12.129997674813069 + (24.259995349626138 * t34)))
                    - (theta2_dot
                        * (t0 * 2.105744072593459 + (4.211488145186918 * t34))))));
    chv[3] = t44 + ((-t41) * 33.182588508840745 - t43);
    chv[4] = t43 + (t41 * 33.182588508840745) - t44;
}

/// Partial derivatives `dm0[k] = ∂M0/∂ζk`, `dcm[k] = ∂Cm/∂ζk`, for the joint-space model (docs/model.md §3).
pub fn mass_matrix_partials(
    zeta: &[f64; DOF],
    trig: &Trig,
    dm0: &mut [[[f64; DOF]; DOF]; DOF],
    dcm: &mut [[[f64; DOF]; DOF]; DOF],
) {
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t0 = s_tip1 * c2 + (c_tip1 * s2);
    let t1 = t0 * -2.473170373754978;
    let t2 = t0 * -1.3706369085224004;
    let t3 = t0 * -7.123266135118847;
    let t4 = t0 * -3.9477310490332127;
    let q21 = zeta[3];
    let t5 = q21 * 3.0;
    let q22 = zeta[4];
    let t6 = 3.0 * q22;
    let t7 = t0 * -4.211488145186918;
    let t8 = t0 * 4.211488145186918;
    let t9 = t0 * -12.129997674813069;
    let t10 = t0 * 12.129997674813069;
    let t11 = q21 - q22;
    let q11 = zeta[2];
    let t12 = c_tip1 * c2 - (s_tip1 * s2);
    let t13 = q21 * 2.473170373754978 + (q22 * 1.3706369085224004);
    let t14 = t12
        * (q11 * 1.5793080544450941 - (q21 * 1.4093851608713261)
            - (q22 * 0.7810846111992943)) - (t0 * (q11 * t13 + 0.8999999999999999));
    let t15 = q11 * 4.548749128054901;
    let t16 = t12 * (t15 - (q21 * 6.532504778821069) - (q22 * 3.620329699064306))
        - (t0
            * (q11 * (q21 * 7.123266135118846 + (q22 * 3.9477310490332123))
                + 4.171502910747423));
    let t17 = q11 * t12;
    let t18 = 2.473170373754978 * t17 - (t0 * 1.4093851608713261);
    let t19 = 1.3706369085224004 * t17 - (t0 * 0.7810846111992943);
    let t20 = t0 * -1.5793080544450941 - (t12 * t13);
    let t21 = q21 * 7.123266135118847 + (q22 * 3.9477310490332127);
    let t22 = t12 * (t15 - (q21 * 1.5861640313111125) - (q22 * 0.8790558820195049))
        - (t0 * (q11 * t21 + 1.0128868018572341));
    let t23 = t12
        * (q11 * 13.10138232483735 - (q21 * 11.691761960914882)
            - (q22 * 6.479602311003511))
        - (t0
            * (q11 * (q21 * 20.516548706141823 + (q22 * 11.370320132632099))
                + 7.466082414489167));
    let t24 = t17 * 7.123266135118847 - (t0 * 1.5861640313111125);
    let t25 = t17 * 3.9477310490332127 - (t0 * 0.8790558820195049);
    let t26 = t0 * -4.548749128054901 - (t12 * t21);
    let t27 = q21 * 8.640649521007763;
    let t28 = t27 - (t0 * 2.473170373754978);
    let t29 = q22 * 8.640649521007763;
    let t30 = t29 - (t0 * 1.3706369085224004);
    let t31 = t11 * q11;
    let t32 = 4.211488145186918 * q11;
    let t33 = t12 * (q11 * 2.105744072593459 - (q21 * 2.4) + (q22 * 2.4))
        - (t0 * (1.2 + (t11 * t32)));
    let t34 = 12.129997674813069 * t31;
    let t35 = q11 * 6.0649988374065344;
    let t36 = t12 * (t35 - (q21 * 11.124007761993127) + (q22 * 11.124007761993127))
        - (t0 * (5.5620038809965635 + t34));
    let t37 = t12 * t32 - (t0 * 2.4);
    let t38 = -t37;
    let t39 = t11 * t12;
    let t40 = t0 * -2.105744072593459 - (4.211488145186918 * t39);
    let t41 = t12 * (t35 - (q21 * 2.7010314716192916) + (q22 * 2.7010314716192916))
        - (t0 * (t34 + 1.3505157358096458));
    let t42 = t12
        * (q11 * 17.468509766449802 - (q21 * 19.909553105304447)
            + (q22 * 19.909553105304447))
        - (t0 * (9.954776552652223 + (t31 * 34.937019532899605)));
    let t43 = 12.129997674813069 * t17 - (t0 * 2.7010314716192916);
    let t44 = -t43;
    let t45 = t0 * -6.0649988374065344 - (12.129997674813069 * t39);
    let t46 = t5 + t18;
    let t47 = t27 - (t0 * 6.532504778821069) + (7.123266135118846 * t17);
    let t48 = t6 + t19;
    let t49 = t29 - (t0 * 3.620329699064306) + (3.9477310490332123 * t17);
    let t50 = 12.129997674813069 * q11;
    let t51 = q21 * 23.0417320560207 - (q22 * 23.0417320560207);
    let t52 = t51 - t8;
    let t53 = q21 * 66.36517701768149 - (q22 * 66.36517701768149)
        - (t0 * 24.259995349626138);
    let t54 = -t52;
    let t55 = q21 * 8.0;
    let t56 = q22 * 8.0;
    let t57 = t55 - t56 - (t0 * 4.8) + (t17 * 8.422976290373835);
    let t58 = t37 + t55 - t56;
    let t59 = t51 - (t0 * 11.124007761993127) + (t12 * t50);
    let t60 = -t58;
    let t61 = -t59;
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[1][0][0] = t12
        * (q11 * 3.1586161088901883 - (q21 * 2.8187703217426523)
            - (q22 * 1.5621692223985886))
        - (t0
            * (q11 * (q21 * 4.946340747509956 + (q22 * 2.7412738170448008))
                + 1.7999999999999998));
    dm0[1][0][1] = t14;
    dm0[1][0][2] = t16;
    dm0[1][0][3] = t18;
    dm0[1][0][4] = t19;
    dm0[1][1][0] = t14;
    dm0[1][1][2] = t20;
    dm0[1][2][0] = t16;
    dm0[1][2][1] = t20;
    dm0[1][2][2] = t0 * -9.097498256109802
        - (t12 * (q21 * 14.246532270237692 + (q22 * 7.8954620980664245)));
    dm0[1][2][3] = t1;
    dm0[1][2][4] = t2;
    dm0[1][3][0] = t18;
    dm0[1][3][2] = t1;
    dm0[1][4][0] = t19;
    dm0[1][4][2] = t2;
    dm0[2][0][0] = t12
        * (q11 * 9.097498256109802 - (q21 * 3.172328062622225)
            - (q22 * 1.7581117640390098))
        + (q11 * 26.97079049631243
            - (t0
                * (q11 * (q21 * 14.246532270237694 + (q22 * 7.895462098066425))
                    + 2.0257736037144682)));
    dm0[2][0][1] = t22;
    dm0[2][0][2] = t23;
    dm0[2][0][3] = t24;
    dm0[2][0][4] = t25;
    dm0[2][1][0] = t22;
    dm0[2][1][2] = t26;
    dm0[2][2][0] = t23;
    dm0[2][2][1] = t26;
    dm0[2][2][2] = t0 * -26.2027646496747
        - (t12 * (q21 * 41.033097412283645 + (q22 * 22.740640265264197)));
    dm0[2][2][3] = t3;
    dm0[2][2][4] = t4;
    dm0[2][3][0] = t24;
    dm0[2][3][2] = t3;
    dm0[2][4][0] = t25;
    dm0[2][4][2] = t4;
    dm0[3][0][0] = t5 - (t0 * 2.8187703217426523) + (4.946340747509956 * t17);
    dm0[3][0][1] = t46;
    dm0[3][0][2] = t47;
    dm0[3][1][0] = t46;
    dm0[3][1][1] = t5;
    dm0[3][1][2] = t28;
    dm0[3][2][0] = t47;
    dm0[3][2][1] = t28;
    dm0[3][2][2] = q21 * 24.886941381630557 - (t0 * 14.246532270237692);
    dm0[4][0][0] = t6 - (t0 * 1.5621692223985886) + (2.7412738170448008 * t17);
    dm0[4][0][1] = t48;
    dm0[4][0][2] = t49;
    dm0[4][1][0] = t48;
    dm0[4][1][1] = t6;
    dm0[4][1][2] = t30;
    dm0[4][2][0] = t49;
    dm0[4][2][1] = t30;
    dm0[4][2][2] = q22 * 24.886941381630557 - (t0 * 7.8954620980664245);
    dcm[1][0][0] = t12 * (t32 - (q21 * 4.8) + (q22 * 4.8))
        - (t0 * (2.4 + (t31 * 8.422976290373835)));
    dcm[1][0][1] = t33;
    dcm[1][0][2] = t36;
    dcm[1][0][3] = t37;
    dcm[1][0][4] = t38;
    dcm[1][1][0] = t33;
    dcm[1][1][2] = t40;
    dcm[1][2][0] = t36;
    dcm[1][2][1] = t40;
    dcm[1][2][2] = t9 - (t39 * 24.259995349626138);
    dcm[1][2][3] = t7;
    dcm[1][2][4] = t8;
    dcm[1][3][0] = t37;
    dcm[1][3][2] = t7;
    dcm[1][4][0] = t38;
    dcm[1][4][2] = t8;
    dcm[2][0][0] = t12 * (t50 - (q21 * 5.402062943238583) + (q22 * 5.402062943238583))
        + (q11 * 8.868316198524973
            - (t0 * (2.7010314716192916 + (t31 * 24.259995349626138))));
    dcm[2][0][1] = t41;
    dcm[2][0][2] = t42;
    dcm[2][0][3] = t43;
    dcm[2][0][4] = t44;
    dcm[2][1][0] = t41;
    dcm[2][1][2] = t45;
    dcm[2][2][0] = t42;
    dcm[2][2][1] = t45;
    dcm[2][2][2] = t0 * -34.937019532899605 - (t39 * 69.87403906579921);
    dcm[2][2][3] = t9;
    dcm[2][2][4] = t10;
    dcm[2][3][0] = t43;
    dcm[2][3][2] = t9;
    dcm[2][4][0] = t44;
    dcm[2][4][2] = t10;
    dcm[3][0][0] = t57;
    dcm[3][0][1] = t58;
    dcm[3][0][2] = t59;
    dcm[3][1][0] = t58;
    dcm[3][1][1] = t11 * 8.0;
    dcm[3][1][2] = t52;
    dcm[3][2][0] = t59;
    dcm[3][2][1] = t52;
    dcm[3][2][2] = t53;
    dcm[4][0][0] = -t57;
    dcm[4][0][1] = t60;
    dcm[4][0][2] = t61;
    dcm[4][1][0] = t60;
    dcm[4][1][1] = 8.0 * (-t11);
    dcm[4][1][2] = t54;
    dcm[4][2][0] = t61;
    dcm[4][2][1] = t54;
    dcm[4][2][2] = -t53;
}

/// Payload point r_p(ζ) in the inertial frame, the fixed base's mount at the origin (m) (docs/model.md §2): the last link's end point `(l0, 0) + Σi R(αi)(li, Σj φij(li) qij)`, lengths in [`parameters`], tip values φij(li) in [`modal`] (zero on pinned-pinned links).
pub fn payload_position(zeta: &[f64; DOF], trig: &Trig) -> [f64; 2] {
    let c1 = trig.cos[0];
    let q11 = zeta[2];
    let s1 = trig.sin[0];
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let t0 = s1 * c_tip1 + (c1 * s_tip1);
    let t1 = c1 * c_tip1 - (s1 * s_tip1);
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t2 = t1 * c2 - (t0 * s2);
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t3 = q21 - q22;
    let t4 = t0 * c2 + (t1 * s2);
    [
        t2 + (c1 * 1.2 - (q11 * s1 * 2.105744072593459)) - (t3 * t4 * 2.0),
        t4 + (s1 * 1.2 + (2.105744072593459 * (c1 * q11))) + (2.0 * (t2 * t3)),
    ]
}

/// J_p = ∂r_p/∂ζ (2 × DOF, jp[axis][coordinate]); Cm = J_pᵀ J_p.
pub fn payload_jacobian(zeta: &[f64; DOF], trig: &Trig, jp: &mut [[f64; DOF]; 2]) {
    let s1 = trig.sin[0];
    let c1 = trig.cos[0];
    let s_tip1 = trig.tip_sin[0];
    let c_tip1 = trig.tip_cos[0];
    let t0 = s1 * c_tip1 + (c1 * s_tip1);
    let t1 = c1 * c_tip1 - (s1 * s_tip1);
    let s2 = trig.sin[1];
    let c2 = trig.cos[1];
    let t2 = t0 * c2 + (t1 * s2);
    let t3 = t2 * 2.0;
    let t4 = t1 * c2 - (t0 * s2);
    let t5 = 2.0 * t4;
    let q21 = zeta[3];
    let q22 = zeta[4];
    let t6 = q21 - q22;
    let t7 = (-t2) - (t5 * t6);
    let t8 = t4 - (t3 * t6);
    let t9 = c1 * 2.105744072593459;
    let q11 = zeta[2];
    jp[0][0] = t7 - (s1 * 1.2) - (t9 * q11);
    jp[0][1] = t7;
    jp[0][2] = s1 * -2.105744072593459 - (t2 * 2.8802165070025874)
        - (t4 * t6 * 5.760433014005175);
    jp[0][3] = t2 * -2.0;
    jp[0][4] = t3;
    jp[1][0] = t8 + (c1 * 1.2) - (2.105744072593459 * (s1 * q11));
    jp[1][1] = t8;
    jp[1][2] = t9 + (t4 * 2.8802165070025874) - (t2 * t6 * 5.760433014005175);
    jp[1][3] = t5;
    jp[1][4] = -2.0 * t4;
}

/// Mode shape φ of modal coordinate `mode` (0-based among the [`MODES`], ζ order: `ζ[MODE_START + mode]`) at `x` (m) from the root of its link [`MODE_LINK`], 0 ≤ x ≤ l ([`LINK_LENGTHS`]): the Euler–Bernoulli eigenfunction of the derivation, normalised to ∫₀ˡ φ² dx = l (docs/model.md §1.4), so the link deflects by u(x) = Σ φ(x) q over its modes. A `mode` ≥ [`MODES`] has no shape and gives 0.0.
pub fn mode_shape(mode: usize, x: f64) -> f64 {
    match mode {
        0 => {
            modal::LINK1_MODE1_AMPLITUDE
                * clamped_free(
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
    pub const LINK1_MODE1_BETA: f64 = 0.8769298390033964;
    /// Link 1, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK1_MODE1_SIGMA: f64 = 0.7792373982744781;
    /// Link 1, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK1_MODE1_ONE_MINUS_SIGMA: f64 = 0.2207626017255219;
    /// Link 1, mode 1: tip deflection φ(l).
    pub const LINK1_MODE1_TIP: f64 = 2.105744072593459;
    /// Link 1, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK1_MODE1_INTEGRAL: f64 = 0.9192188538141713;
    /// Link 1, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK1_MODE1_FIRST_MOMENT: f64 = 0.8133224467688069;
    /// Link 1, mode 1: modal stiffness EI ∫ (φ″)² dx (N/m).
    pub const LINK1_MODE1_STIFFNESS: f64 = 316.1549577092544;
    /// Link 1, mode 1: scale of the tip-loaded cantilever shape, so that ∫₀ˡ φ² dx = l.
    pub const LINK1_MODE1_AMPLITUDE: f64 = 2.606062759466962;
    /// Link 1, mode 1: tip slope φ′(l) (1/m), which turns the next link's frame.
    pub const LINK1_MODE1_SLOPE: f64 = 2.8802165070025874;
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
