//! The model's dynamics; see the crate documentation. Generated from models/chain3.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 12;

/// Number of links.
pub const LINKS: usize = 3;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 6;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [2, 1, 3];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [0, 0, 1, 2, 2, 2];

/// Base coordinates at the start of ζ: 3 (x0, y0, θ0) for a free-floating base, 0 for a fixed one.
pub const BASE_COORDINATES: usize = 3;

/// Index in ζ of θ1: ζ is ordered base, joints, then modes, so the joints are `ζ[JOINT_START..MODE_START]`.
pub const JOINT_START: usize = BASE_COORDINATES;

/// Index in ζ of the first modal coordinate: the modes, link by link, are `ζ[MODE_START..DOF]`.
pub const MODE_START: usize = BASE_COORDINATES + JOINTS;

const _: () = assert!(MODE_START + MODES == DOF);

/// Number of joint angles whose sine and cosine the functions take.
pub const ANGLES: usize = 4;

/// Coordinate names in ζ order: base, joints, then modes.
pub const COORDINATES: [&str; DOF] = [
    "x0",
    "y0",
    "theta0",
    "theta1",
    "theta2",
    "theta3",
    "q11",
    "q12",
    "q21",
    "q31",
    "q32",
    "q33",
];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [2, 3, 4, 5];

/// True when the base is free-floating (ζ starts with x0, y0, θ0).
pub const FREE_FLOATING: bool = true;

/// Diagonal of the stiffness matrix K (zero on rigid coordinates), kij = EIi βij⁴ li.
pub const STIFFNESS: [f64; DOF] = [
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    293.0337983603244,
    11508.59421661324,
    2254.840070231538,
    370.87090104978563,
    14565.564555401135,
    114196.38799174354,
];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Sines and cosines of the joint angles theta0, theta1, theta2, theta3, the only transcendental inputs.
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
        let (s3, c3) = sin_cos(zeta[5]);
        Trig {
            sin: [s0, s1, s2, s3],
            cos: [c0, c1, c2, c3],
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
    let t1 = t0 * -12.723462902178316;
    let t2 = t0 * 7.247288472001763;
    let t3 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t4 = t0 * c2 + (t3 * s2);
    let t5 = t4 * -2.1607591587770547;
    let t6 = t3 * c2 - (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t7 = t4 * c3 + (t6 * s3);
    let t8 = t7 * -1.1744876340594386;
    let t9 = t7 * -0.6509038426660786;
    let t10 = t7 * -0.38163794529915884;
    let t11 = t3 * 12.723462902178316;
    let t12 = t3 * -7.247288472001763;
    let t13 = t6 * 2.1607591587770547;
    let t14 = t6 * c3 - (t4 * s3);
    let t15 = t14 * 1.1744876340594386;
    let t16 = t14 * 0.6509038426660786;
    let t17 = t14 * 0.38163794529915884;
    let t18 = c3 * 1.4093851608713261;
    let t19 = 0.853238615564866 + t18;
    let t20 = c3 * 0.7810846111992943;
    let t21 = 0.1361501803295802 + t20;
    let t22 = c3 * 0.45796553435899057;
    let t23 = 0.04862456155461663 + t22;
    let t24 = c2 * 4.321518317554109;
    let t25 = c2 * c3 - (s2 * s3);
    let t26 = t25 * 2.348975268118877;
    let t27 = t25 * 1.3018076853321572;
    let t28 = t25 * 0.7632758905983177;
    let t29 = c2 * -4.321518317554109;
    let t30 = t25 * -2.348975268118877;
    let t31 = t25 * -1.3018076853321572;
    let t32 = t25 * -0.7632758905983177;
    let t33 = t0 * -2.0;
    let t34 = t0 * 2.0;
    let t35 = t7 * -2.0;
    let t36 = t7 * 2.0;
    let t37 = t3 * 2.0;
    let t38 = t3 * -2.0;
    let t39 = t14 * 2.0;
    let t40 = t14 * -2.0;
    let t41 = c3 * 2.4;
    let t42 = 2.0 + t41;
    let t43 = c3 * -2.4 - 2.0;
    let t44 = t25 * 4.0;
    let t45 = t25 * -4.0;
    let q31 = zeta[9];
    let q32 = zeta[10];
    let q33 = zeta[11];
    let t46 = 1.1744876340594386 * q31 + (0.6509038426660786 * q32)
        + (0.38163794529915884 * q33);
    let t47 = t7 * -0.75 - (t14 * t46);
    let t48 = t14 * 0.75 - (t7 * t46);
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t49 = q11 - q12;
    let t50 = s2 * t49;
    let t51 = 1.2964554952662328 + (c2 * 3.2411387381655823 + (4.321518317554109 * t50));
    let t52 = s2 * c3 + (c2 * s3);
    let t53 = 2.348975268118877 * q31 + (1.3018076853321572 * q32)
        + (0.7632758905983177 * q33);
    let t54 = t25 * 1.5 - (t52 * t53);
    let t55 = -t54;
    let t56 = q33 + (q31 - q32);
    let t57 = (-t7) - (t39 * t56);
    let t58 = t14 - (t36 * t56);
    let t59 = t25 * 2.0 - (4.0 * (t52 * t56));
    let t60 = -t59;
    let t61 = c1 * c2 - (s1 * s2);
    let t62 = t51 + (t61 * 1.7286073270216438);
    let t63 = t49 * t52;
    let t64 = 0.853238615564866
        + (t18 + (t25 * 1.7617314510891577) + (2.348975268118877 * t63));
    let t65 = 0.1361501803295802
        + (t20 + (t25 * 0.9763557639991178) + (1.3018076853321572 * t63));
    let t66 = 0.04862456155461663
        + (t22 + (t25 * 0.5724569179487382) + (0.7632758905983177 * t63));
    let t67 = q33 * q33;
    let t68 = 1.5 * (q31 * q31);
    let t69 = 1.5 * (q32 * q32);
    let t70 = 1.5 * t67;
    let t71 = 0.5 + (t68 + t69 + t70);
    let t72 = t57 - (t4 * 1.2);
    let t73 = t58 + (t6 * 1.2);
    let t74 = t59 + (c2 * 2.4);
    let t75 = 3.0 + t74;
    let t76 = -t75;
    let t77 = 2.0 + (t41 + (t25 * 3.0) + (4.0 * t63));
    let t78 = -t77;
    let t79 = -t74;
    let t80 = q33 * 8.0;
    let t81 = q32 * (4.0 * q32 - t80);
    let t82 = q31 * (t80 + (4.0 * q31 - (q32 * 8.0)));
    let t83 = 4.0 * t67;
    let t84 = 1.0 + (t82 + (t81 + t83));
    let q21 = zeta[8];
    let t85 = t47 - (t4 * 4.08) - (t13 * q21);
    let t86 = t48 + (t6 * 4.08) - (2.1607591587770547 * (t4 * q21));
    let t87 = s1 * c2 + (c1 * s2);
    let t88 = c3 * t61 - (s3 * t87);
    let t89 = t64 + (t88 * 0.9395901072475509);
    let t90 = t65 + (t88 * 0.5207230741328629);
    let t91 = t66 + (t88 * 0.3053103562393271);
    let t92 = c2 * 8.16;
    let t93 = 4.321518317554109 * (s2 * q21);
    let t94 = t54 + t92 - t93;
    let t95 = 17.639573770041896 + t94;
    let t96 = t93 - t54 - t92 - 13.18732418851689;
    let t97 = -t94;
    let t98 = t75 + (c1 * 1.6);
    let t99 = -t98;
    let t100 = t88 * 1.6;
    let t101 = t77 + t100;
    let t102 = -t101;
    let t103 = t95 + (c1 * 10.178770321742654);
    let t104 = t96 - (c1 * 5.797830777601411);
    let t105 = t71 + (c3 * 0.8999999999999999)
        - (s3
            * (1.4093851608713261 * q31 + (0.7810846111992943 * q32)
                + (0.45796553435899057 * q33)));
    let t106 = t72 - (t0 * 1.5) - (t37 * t49);
    let t107 = t73 + (t3 * 1.5) - (t34 * t49);
    let t108 = s3 * t56;
    let t109 = t108 * 4.8;
    let t110 = 2.44 + (t82 + (t81 + (t41 + t83)) - t109);
    let t111 = t84 + (c3 * 1.2) - (2.4 * t108);
    let t112 = q11 * 12.723462902178314 - (7.247288472001763 * q12);
    let t113 = t85 - (t0 * 10.274999999999999) - (t3 * t112);
    let t114 = t86 + (t3 * 10.274999999999999) - (t0 * t112);
    let t115 = s3
        * (q31 * 2.8187703217426523 + (q32 * 1.5621692223985886)
            + (q33 * 0.9159310687179811));
    let t116 = 2.4 * (q21 * q21);
    let t117 = c3 * 1.7999999999999998;
    let t118 = 4.82 + (t70 + (t69 + (t68 + (t116 + t117))) - t115);
    let t119 = t106 - (s0 * 0.8);
    let t120 = t107 + (c0 * 0.8);
    let t121 = t113 - (s0 * 8.879999999999999);
    let t122 = t114 + (c0 * 8.879999999999999);
    let t123 = t52
        * (1.5 * q12 - (1.5 * q11) + (q31 * 1.7617314510891577)
            + (q32 * 0.9763557639991178) + (q33 * 0.5724569179487382));
    let t124 = t25 * (1.125 + (q11 * t53 - (q12 * t53)));
    let t125 = t124 + (t105 - t123);
    let t126 = t52 * (2.0 * q12 - (2.0 * q11) + (q31 * 3.0) - (q32 * 3.0) + (q33 * 3.0));
    let t127 = q11 * t56;
    let t128 = t25 * (1.5 + (4.0 * t127 - (4.0 * (q12 * t56))));
    let t129 = t128 + (t111 - t126);
    let t130 = c3 * t87 + (s3 * t61);
    let t131 = t130
        * (q31 * 0.9395901072475509 + (q32 * 0.5207230741328629)
            + (q33 * 0.3053103562393271));
    let t132 = t88 * 0.6000000000000001;
    let t133 = t125 + t132 - t131;
    let t134 = t56 * t130;
    let t135 = t88 * 0.8;
    let t136 = 1.6 * t134;
    let t137 = t129 + t135 - t136;
    let t138 = t128 + (t110 + (c2 * 1.7999999999999998) - t126 + (2.4 * t50));
    let t139 = s2 * (q12 * 8.16 - (q11 * 8.16) + (3.2411387381655823 * q21));
    let t140 = t49 * q21;
    let t141 = c2 * (6.119999999999999 + (4.321518317554109 * t140));
    let t142 = t124 + (t141 + (t118 - t139) - t123);
    let t143 = 4.0 * q11;
    let t144 = q12 * 8.0;
    let t145 = q11 * (t143 - t144);
    let t146 = 4.0 * q12;
    let t147 = t52 * (t146 - t143 + (q31 * 6.0) - (q32 * 6.0) + (q33 * 6.0));
    let t148 = t25 * (3.0 + (8.0 * t127 - (t56 * t144)));
    let t149 = q12 * t146;
    let t150 = c2 * 3.5999999999999996;
    let t151 = t50 * 4.8;
    let t152 = 4.6899999999999995
        + (t148
            + (t82 + (t145 + (t81 + (t83 + (t41 + (t149 + t150)) + t151))) - t109
                - t147));
    let t153 = q11 * (22.9 * q11 - (q12 * 36.8));
    let t154 = s2 * (q12 * 16.32 - (q11 * 16.32) + (q21 * 6.482277476331165));
    let t155 = c2 * (12.239999999999998 + (t140 * 8.643036635108219));
    let t156 = t52
        * (q12 * 3.0 - (q11 * 3.0) + (q31 * 3.5234629021783155)
            + (q32 * 1.9527115279982357) + (q33 * 1.1449138358974764));
    let t157 = q31 * 4.697950536237754 + (q32 * 2.6036153706643144)
        + (q33 * 1.5265517811966354);
    let t158 = t25 * (2.25 + (q11 * t157 - (q12 * t157)));
    let t159 = 22.9 * (q12 * q12);
    let t160 = t61 * 0.96;
    let t161 = t135 + (t138 + t160) - t136;
    let t162 = 2.4 * q21;
    let t163 = q21 * (1.7286073270216438 * t87 - t162);
    let t164 = t61 * 3.264;
    let t165 = 4.82
        + (t124
            + (t141
                + (t70 + (t69 + (t68 + (t117 + (t132 + t164)))) - t115 - t163 - t131
                    - t139) - t123));
    let t166 = s1 * t49;
    let t167 = t135 + (t160 + (t152 + (c1 * 1.2000000000000002))) - (1.6 * t166) - t136;
    let t168 = 18.545
        + (t158
            + (t155
                + (t153
                    + (t70
                        + (t69
                            + (t68 + (t117 + (t132 + (t164 + (t159 + (c1 * 8.22))))))))
                    - t115 - t154) - t156) - t163
            - (s1 * (q11 * 10.178770321742652 - (q12 * 5.79783077760141))) - t131);
    m0[0][0] = 36.1;
    m0[0][1] = 0.0;
    m0[0][2] = t121;
    m0[0][3] = t113;
    m0[0][4] = t85;
    m0[0][5] = t47;
    m0[0][6] = t1;
    m0[0][7] = t2;
    m0[0][8] = t5;
    m0[0][9] = t8;
    m0[0][10] = t9;
    m0[0][11] = t10;
    m0[1][0] = 0.0;
    m0[1][1] = 36.1;
    m0[1][2] = t122;
    m0[1][3] = t114;
    m0[1][4] = t86;
    m0[1][5] = t48;
    m0[1][6] = t11;
    m0[1][7] = t12;
    m0[1][8] = t13;
    m0[1][9] = t15;
    m0[1][10] = t16;
    m0[1][11] = t17;
    m0[2][0] = t121;
    m0[2][1] = t122;
    m0[2][2] = 37.649
        + (t158
            + (t155
                + (t153
                    + (t70
                        + (t69
                            + (t68
                                + (t117
                                    + (t159 + (c1 * 16.44) + (t61 * 6.528)
                                        + (t88 * 1.2000000000000002)))))
                        - (q21 * (t87 * 3.4572146540432875 - t162)))
                    - (s1 * (q11 * 20.357540643485304 - (q12 * 11.59566155520282)))
                    - t115
                    - (t130
                        * (q31 * 1.8791802144951018 + (q32 * 1.0414461482657258)
                            + (q33 * 0.6106207124786542))) - t154) - t156));
    m0[2][3] = t168;
    m0[2][4] = t165;
    m0[2][5] = t133;
    m0[2][6] = t103;
    m0[2][7] = t104;
    m0[2][8] = t62;
    m0[2][9] = t89;
    m0[2][10] = t90;
    m0[2][11] = t91;
    m0[3][0] = t113;
    m0[3][1] = t114;
    m0[3][2] = t168;
    m0[3][3] = 18.545
        + (t158
            + (t155
                + (t153 + (t70 + (t69 + (t68 + (t117 + (t116 + t159))))) - t115 - t154)
                - t156));
    m0[3][4] = t142;
    m0[3][5] = t125;
    m0[3][6] = t95;
    m0[3][7] = t96;
    m0[3][8] = t51;
    m0[3][9] = t64;
    m0[3][10] = t65;
    m0[3][11] = t66;
    m0[4][0] = t85;
    m0[4][1] = t86;
    m0[4][2] = t165;
    m0[4][3] = t142;
    m0[4][4] = t118;
    m0[4][5] = t105;
    m0[4][6] = t94;
    m0[4][7] = t97;
    m0[4][8] = 1.2964554952662328;
    m0[4][9] = t19;
    m0[4][10] = t21;
    m0[4][11] = t23;
    m0[5][0] = t47;
    m0[5][1] = t48;
    m0[5][2] = t133;
    m0[5][3] = t125;
    m0[5][4] = t105;
    m0[5][5] = t71;
    m0[5][6] = t54;
    m0[5][7] = t55;
    m0[5][8] = 0.0;
    m0[5][9] = 0.853238615564866;
    m0[5][10] = 0.1361501803295802;
    m0[5][11] = 0.04862456155461663;
    m0[6][0] = t1;
    m0[6][1] = t11;
    m0[6][2] = t103;
    m0[6][3] = t95;
    m0[6][4] = t94;
    m0[6][5] = t54;
    m0[6][6] = 22.9;
    m0[6][7] = -18.4;
    m0[6][8] = t24;
    m0[6][9] = t26;
    m0[6][10] = t27;
    m0[6][11] = t28;
    m0[7][0] = t2;
    m0[7][1] = t12;
    m0[7][2] = t104;
    m0[7][3] = t96;
    m0[7][4] = t97;
    m0[7][5] = t55;
    m0[7][6] = -18.4;
    m0[7][7] = 22.9;
    m0[7][8] = t29;
    m0[7][9] = t30;
    m0[7][10] = t31;
    m0[7][11] = t32;
    m0[8][0] = t5;
    m0[8][1] = t13;
    m0[8][2] = t62;
    m0[8][3] = t51;
    m0[8][4] = 1.2964554952662328;
    m0[8][5] = 0.0;
    m0[8][6] = t24;
    m0[8][7] = t29;
    m0[8][8] = 2.4;
    m0[8][9] = 0.0;
    m0[8][10] = 0.0;
    m0[8][11] = 0.0;
    m0[9][0] = t8;
    m0[9][1] = t15;
    m0[9][2] = t89;
    m0[9][3] = t64;
    m0[9][4] = t19;
    m0[9][5] = 0.853238615564866;
    m0[9][6] = t26;
    m0[9][7] = t30;
    m0[9][8] = 0.0;
    m0[9][9] = 1.5;
    m0[9][10] = 0.0;
    m0[9][11] = 0.0;
    m0[10][0] = t9;
    m0[10][1] = t16;
    m0[10][2] = t90;
    m0[10][3] = t65;
    m0[10][4] = t21;
    m0[10][5] = 0.1361501803295802;
    m0[10][6] = t27;
    m0[10][7] = t31;
    m0[10][8] = 0.0;
    m0[10][9] = 0.0;
    m0[10][10] = 1.5;
    m0[10][11] = 0.0;
    m0[11][0] = t10;
    m0[11][1] = t17;
    m0[11][2] = t91;
    m0[11][3] = t66;
    m0[11][4] = t23;
    m0[11][5] = 0.04862456155461663;
    m0[11][6] = t28;
    m0[11][7] = t32;
    m0[11][8] = 0.0;
    m0[11][9] = 0.0;
    m0[11][10] = 0.0;
    m0[11][11] = 1.5;
    cm[0][0] = 1.0;
    cm[0][1] = 0.0;
    cm[0][2] = t119;
    cm[0][3] = t106;
    cm[0][4] = t72;
    cm[0][5] = t57;
    cm[0][6] = t33;
    cm[0][7] = t34;
    cm[0][8] = 0.0;
    cm[0][9] = t35;
    cm[0][10] = t36;
    cm[0][11] = t35;
    cm[1][0] = 0.0;
    cm[1][1] = 1.0;
    cm[1][2] = t120;
    cm[1][3] = t107;
    cm[1][4] = t73;
    cm[1][5] = t58;
    cm[1][6] = t37;
    cm[1][7] = t38;
    cm[1][8] = 0.0;
    cm[1][9] = t39;
    cm[1][10] = t40;
    cm[1][11] = t39;
    cm[2][0] = t119;
    cm[2][1] = t120;
    cm[2][2] = 5.33
        + (t148
            + (t82
                + (t145
                    + (t81
                        + (t151
                            + (t83
                                + (t41
                                    + (t100
                                        + (t150
                                            + (t149 + (c1 * 2.4000000000000004) + (t61 * 1.92)))))))))
                - (t166 * 3.2) - t109 - (t134 * 3.2) - t147));
    cm[2][3] = t167;
    cm[2][4] = t161;
    cm[2][5] = t137;
    cm[2][6] = t98;
    cm[2][7] = t99;
    cm[2][8] = 0.0;
    cm[2][9] = t101;
    cm[2][10] = t102;
    cm[2][11] = t101;
    cm[3][0] = t106;
    cm[3][1] = t107;
    cm[3][2] = t167;
    cm[3][3] = t152;
    cm[3][4] = t138;
    cm[3][5] = t129;
    cm[3][6] = t75;
    cm[3][7] = t76;
    cm[3][8] = 0.0;
    cm[3][9] = t77;
    cm[3][10] = t78;
    cm[3][11] = t77;
    cm[4][0] = t72;
    cm[4][1] = t73;
    cm[4][2] = t161;
    cm[4][3] = t138;
    cm[4][4] = t110;
    cm[4][5] = t111;
    cm[4][6] = t74;
    cm[4][7] = t79;
    cm[4][8] = 0.0;
    cm[4][9] = t42;
    cm[4][10] = t43;
    cm[4][11] = t42;
    cm[5][0] = t57;
    cm[5][1] = t58;
    cm[5][2] = t137;
    cm[5][3] = t129;
    cm[5][4] = t111;
    cm[5][5] = t84;
    cm[5][6] = t59;
    cm[5][7] = t60;
    cm[5][8] = 0.0;
    cm[5][9] = 2.0;
    cm[5][10] = -2.0;
    cm[5][11] = 2.0;
    cm[6][0] = t33;
    cm[6][1] = t37;
    cm[6][2] = t98;
    cm[6][3] = t75;
    cm[6][4] = t74;
    cm[6][5] = t59;
    cm[6][6] = 4.0;
    cm[6][7] = -4.0;
    cm[6][8] = 0.0;
    cm[6][9] = t44;
    cm[6][10] = t45;
    cm[6][11] = t44;
    cm[7][0] = t34;
    cm[7][1] = t38;
    cm[7][2] = t99;
    cm[7][3] = t76;
    cm[7][4] = t79;
    cm[7][5] = t60;
    cm[7][6] = -4.0;
    cm[7][7] = 4.0;
    cm[7][8] = 0.0;
    cm[7][9] = t45;
    cm[7][10] = t44;
    cm[7][11] = t45;
    cm[8][0] = 0.0;
    cm[8][1] = 0.0;
    cm[8][2] = 0.0;
    cm[8][3] = 0.0;
    cm[8][4] = 0.0;
    cm[8][5] = 0.0;
    cm[8][6] = 0.0;
    cm[8][7] = 0.0;
    cm[8][8] = 0.0;
    cm[8][9] = 0.0;
    cm[8][10] = 0.0;
    cm[8][11] = 0.0;
    cm[9][0] = t35;
    cm[9][1] = t39;
    cm[9][2] = t101;
    cm[9][3] = t77;
    cm[9][4] = t42;
    cm[9][5] = 2.0;
    cm[9][6] = t44;
    cm[9][7] = t45;
    cm[9][8] = 0.0;
    cm[9][9] = 4.0;
    cm[9][10] = -4.0;
    cm[9][11] = 4.0;
    cm[10][0] = t36;
    cm[10][1] = t40;
    cm[10][2] = t102;
    cm[10][3] = t78;
    cm[10][4] = t43;
    cm[10][5] = -2.0;
    cm[10][6] = t45;
    cm[10][7] = t44;
    cm[10][8] = 0.0;
    cm[10][9] = -4.0;
    cm[10][10] = 4.0;
    cm[10][11] = -4.0;
    cm[11][0] = t35;
    cm[11][1] = t39;
    cm[11][2] = t101;
    cm[11][3] = t77;
    cm[11][4] = t42;
    cm[11][5] = 2.0;
    cm[11][6] = t44;
    cm[11][7] = t45;
    cm[11][8] = 0.0;
    cm[11][9] = 4.0;
    cm[11][10] = -4.0;
    cm[11][11] = 4.0;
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
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t5 = t0 * c2 - (t4 * s2);
    let theta2_dot = zeta_dot[4];
    let t6 = t1 + theta2_dot;
    let t7 = t4 * c2 + (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t8 = t5 * c3 - (t7 * s3);
    let theta3_dot = zeta_dot[5];
    let t9 = t6 + theta3_dot;
    let t10 = t8 * t9;
    let t11 = -t10;
    let t12 = t1 * t4;
    let t13 = -t12;
    let t14 = t7 * c3 + (t5 * s3);
    let t15 = t9 * t14;
    let t16 = -t15;
    let q11_dot = zeta_dot[6];
    let t17 = t0 * q11_dot * 8.881784197001252e-16;
    let t18 = 8.881784197001252e-16 * (t4 * q11_dot);
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t19 = s2 * c3 + (c2 * s3);
    let q21 = zeta[8];
    let t20 = c2 * q21;
    let q31 = zeta[9];
    let t21 = c2 * c3 - (s2 * s3);
    let t22 = q31 * t21;
    let q32 = zeta[10];
    let t23 = t21 * q32;
    let q33 = zeta[11];
    let t24 = t21 * q33;
    let t25 = q12 * 22.9 - (q11 * 18.4);
    let t26 = s1 * 5.79783077760141;
    let t27 = s2 * 8.16;
    let t28 = t19 * 1.5;
    let t29 = t20 * 4.321518317554109;
    let t30 = t22 * 2.348975268118877;
    let t31 = t23 * 1.3018076853321572;
    let t32 = t24 * 0.7632758905983177;
    let t33 = s1 * c2 + (c1 * s2);
    let t34 = c2 * q11;
    let t35 = c2 * q12;
    let t36 = q21 * 2.4;
    let t37 = t33 * 1.7286073270216438;
    let t38 = s2 * 3.2411387381655823;
    let t39 = 4.321518317554109 * t34;
    let t40 = 4.321518317554109 * t35;
    let t41 = c1 * c2 - (s1 * s2);
    let t42 = c3 * t33 + (s3 * t41);
    let t43 = q11 * t21;
    let t44 = q12 * t21;
    let t45 = q31 * 1.5;
    let t46 = t42 * 0.9395901072475509;
    let t47 = t19 * 1.7617314510891577;
    let t48 = s3 * 1.4093851608713261;
    let t49 = 2.348975268118877 * t43;
    let t50 = 2.348975268118877 * t44;
    let t51 = q32 * 1.5;
    let t52 = t42 * 0.5207230741328629;
    let t53 = t19 * 0.9763557639991178;
    let t54 = s3 * 0.7810846111992943;
    let t55 = 1.3018076853321572 * t43;
    let t56 = 1.3018076853321572 * t44;
    let t57 = q33 * 1.5;
    let t58 = t42 * 0.3053103562393271;
    let t59 = t19 * 0.5724569179487382;
    let t60 = s3 * 0.45796553435899057;
    let t61 = 0.7632758905983177 * t43;
    let t62 = 0.7632758905983177 * t44;
    let t63 = t39 + (t36 - t38) - t40;
    let t64 = t49 + (t45 - t47 - t48) - t50;
    let t65 = t55 + (t51 - t53 - t54) - t56;
    let t66 = t61 + (t57 - t59 - t60) - t62;
    let t67 = t32 + (t31 + (t30 + (t29 + (t27 + t28))));
    let t68 = -t67;
    let t69 = t45 - t48;
    let t70 = t51 - t54;
    let t71 = t57 - t60;
    let q31_dot = zeta_dot[9];
    let q32_dot = zeta_dot[10];
    let q33_dot = zeta_dot[11];
    let t72 = 1.5 * (q33 * q33_dot + (q31 * q31_dot + (q32 * q32_dot)));
    let t73 = t32 + (t31 + (t28 + t30));
    let t74 = -t73;
    let t75 = s2 * t6;
    let t76 = t9 * t19;
    let t77 = -t76;
    let t78 = t1 * s2;
    let t79 = t1 * t19;
    let t80 = -t79;
    let t81 = t11 * 2.0;
    let t82 = t16 * 2.0;
    let t83 = q11 * 4.0;
    let t84 = q12 * 4.0;
    let t85 = t83 - t84;
    let t86 = s1 * 1.6;
    let t87 = s2 * 2.4;
    let t88 = t19 * 2.0;
    let t89 = t85 - t86 + t87 + t88 + (t22 * 4.0) - (t23 * 4.0) + (t24 * 4.0);
    let t90 = q31 * 4.0;
    let t91 = q32 * 4.0;
    let t92 = q33 * 4.0;
    let t93 = t90 - t91 + t92;
    let t94 = t42 * 1.6;
    let t95 = t19 * 3.0;
    let t96 = s3 * 2.4;
    let t97 = t21 * t83;
    let t98 = t21 * t84;
    let t99 = t93 - t94 - t95 - t96 + t97 - t98;
    let t100 = t9 * t99;
    let t101 = t21 * t90;
    let t102 = t21 * t91;
    let t103 = t21 * t92;
    let t104 = t88 + (t85 + t87) + t101 - t102 + t103;
    let t105 = t1 * t104;
    let t106 = t1 * (-t104);
    let t107 = t97 + (t93 - t95 - t96) - t98;
    let t108 = t9 * t107;
    let t109 = -t107;
    let t110 = t103 + (t101 + (t87 + t88) - t102);
    let t111 = -t110;
    let t112 = t93 - t96;
    let t113 = t9 * t112;
    let t114 = -t112;
    let t115 = t103 + (t88 + t101 - t102);
    let t116 = -t115;
    let t117 = t9 * t93;
    let t118 = t9 * (-t93);
    let t119 = t77 * 4.0;
    let t120 = t76 * 4.0;
    let t121 = t79 * 4.0;
    let t122 = t80 * 4.0;
    let t123 = 1.1744876340594386 * q31_dot + (0.6509038426660786 * q32_dot)
        + (0.38163794529915884 * q33_dot);
    let t124 = t8 * t123;
    let t125 = t14 * q31;
    let t126 = t14 * q32;
    let t127 = t14 * q33;
    let t128 = t8 * 0.75;
    let t129 = 1.1744876340594386 * t125 - t128 + (0.6509038426660786 * t126)
        + (0.38163794529915884 * t127);
    let t130 = t14 * t123;
    let t131 = t8 * q31;
    let t132 = t8 * q32;
    let t133 = t8 * q33;
    let t134 = t14 * -0.75;
    let t135 = t134 - (1.1744876340594386 * t131) - (0.6509038426660786 * t132)
        - (0.38163794529915884 * t133);
    let t136 = q31 * 2.348975268118877 + (q32 * 1.3018076853321572)
        + (q33 * 0.7632758905983177);
    let t137 = t21 * t136;
    let t138 = t25 - (s1 * 4.440892098500626e-16) - t27 - t28 - t29 - t137;
    let t139 = t25 - t27 - t28 - t29 - t137;
    let t140 = c3 * q31;
    let t141 = c3 * q32;
    let t142 = c3 * q33;
    let t143 = s3 * 0.8999999999999999 + (1.4093851608713261 * t140)
        + (0.7810846111992943 * t141) + (0.45796553435899057 * t142);
    let t144 = t19
        * (2.348975268118877 * q31_dot + (1.3018076853321572 * q32_dot)
            + (0.7632758905983177 * q33_dot));
    let t145 = -t69;
    let t146 = theta3_dot * t45;
    let t147 = -t70;
    let t148 = theta3_dot * t51;
    let t149 = -t71;
    let t150 = theta3_dot * t57;
    let t151 = q33_dot + (q31_dot - q32_dot);
    let t152 = 2.0 * t125 - t8 - (2.0 * t126) + (2.0 * t127);
    let t153 = 2.0 * (t8 * t151);
    let t154 = 2.0 * t132 - t14 - (2.0 * t131) - (2.0 * t133);
    let t155 = 2.0 * (t14 * t151);
    let t156 = q32 - q31 - q33;
    let t157 = q31_dot + q33_dot;
    let t158 = t93 * t157 + (4.0 * (q32_dot * t156));
    let t159 = 4.0 * (t19 * t151);
    let t160 = 4.0 * (theta3_dot * t156);
    let t161 = t6 * t114 + t160;
    let t162 = -t156;
    let t163 = 4.0 * (theta3_dot * t162);
    let q12_dot = zeta_dot[7];
    let t164 = q11_dot - q12_dot;
    let t165 = 4.321518317554109 * (s2 * t164);
    let t166 = theta2_dot * t36;
    let t167 = 2.0 * (t14 * t162) - t8;
    let t168 = theta3_dot * t167;
    let t169 = t5 * 1.2;
    let t170 = t152 - t169;
    let t171 = (-t14) - (2.0 * (t8 * t162));
    let t172 = theta3_dot * t171;
    let t173 = t7 * 1.2;
    let t174 = t154 - t173;
    let t175 = q11 - q12;
    let t176 = t21 * t175;
    let t177 = 4.0 * t176;
    let t178 = t95 + (t94 - t112) - t177;
    let t179 = q32_dot * t178;
    let t180 = t99 * t157;
    let t181 = c3 * t41 - (s3 * t33);
    let t182 = q31 * t181;
    let t183 = q32 * t181;
    let t184 = q33 * t181;
    let t185 = t19 * (q11 * q31);
    let t186 = t19 * (q12 * q31);
    let t187 = t19 * (q11 * q32);
    let t188 = t19 * (q12 * q32);
    let t189 = t19 * (q11 * q33);
    let t190 = t19 * (q12 * q33);
    let t191 = 1.6 * t183;
    let t192 = t42 * 0.8;
    let t193 = s3 * 1.2;
    let t194 = 1.6 * t182;
    let t195 = 1.6 * t184;
    let t196 = t22 * 3.0;
    let t197 = t23 * 3.0;
    let t198 = t24 * 3.0;
    let t199 = t43 * 2.0;
    let t200 = t44 * 2.0;
    let t201 = 4.0 * t185;
    let t202 = 4.0 * t186;
    let t203 = 4.0 * t187;
    let t204 = 4.0 * t188;
    let t205 = 4.0 * t189;
    let t206 = 4.0 * t190;
    let t207 = 2.4 * t140;
    let t208 = 2.4 * t141;
    let t209 = 2.4 * t142;
    let t210 = t95 - t112 - t177;
    let t211 = q32_dot * t210;
    let t212 = t107 * t157;
    let t213 = t208
        + (t206
            + (t203 + (t202 + (t199 + (t197 - t28 - t193 - t196 - t198) - t200 - t201))
                - t204 - t205) - t207) - t209;
    let t214 = q32_dot * t114;
    let t215 = s3 * -1.2 - (2.4 * (c3 * t162));
    let t216 = t112 * t157;
    let t217 = t216 + (t214 + (theta3_dot * t215));
    let t218 = t208 - t193 - t207 - t209;
    let t219 = t19 * -2.0 - (4.0 * (t21 * t162));
    let t220 = theta3_dot * t219;
    let t221 = -t219;
    let t222 = theta3_dot * t221;
    let q21_dot = zeta_dot[8];
    let t223 = 1.1744876340594386 * q31 + (0.6509038426660786 * q32)
        + (0.38163794529915884 * q33);
    let t224 = t14 * t223 - t128;
    let t225 = theta3_dot * t224;
    let t226 = t5 * 4.08;
    let t227 = 2.1607591587770547 * (t7 * q21);
    let t228 = t129 - t226 + t227;
    let t229 = 2.1607591587770547 * (t5 * q21_dot);
    let t230 = t134 - (t8 * t223);
    let t231 = theta3_dot * t230;
    let t232 = t7 * 4.08;
    let t233 = 2.1607591587770547 * (t5 * q21);
    let t234 = t135 - t232 - t233;
    let t235 = 2.1607591587770547 * (t7 * q21_dot);
    let t236 = 2.348975268118877 * t176;
    let t237 = t69 - t46 - t47 + t236;
    let t238 = q31_dot * t237;
    let t239 = 1.3018076853321572 * t176;
    let t240 = t70 - t52 - t53 + t239;
    let t241 = q32_dot * t240;
    let t242 = 0.7632758905983177 * t176;
    let t243 = t71 - t58 - t59 + t242;
    let t244 = q33_dot * t243;
    let t245 = 1.5 * t43 - t143;
    let t246 = t42 * 0.6000000000000001;
    let t247 = t19 * 1.125;
    let t248 = t22 * 1.7617314510891577;
    let t249 = t23 * 0.9763557639991178;
    let t250 = t24 * 0.5724569179487382;
    let t251 = 1.5 * t44;
    let t252 = 2.348975268118877 * t185;
    let t253 = 2.348975268118877 * t186;
    let t254 = 1.3018076853321572 * t187;
    let t255 = 1.3018076853321572 * t188;
    let t256 = 0.7632758905983177 * t189;
    let t257 = 0.7632758905983177 * t190;
    let x0_dot = zeta_dot[0];
    let y0_dot = zeta_dot[1];
    let t258 = q11 * 22.9 - (q12 * 18.4);
    let t259 = t137 + (t29 + (t28 + (t27 + (t258 - (s1 * 10.178770321742652)))));
    let t260 = t137 + (t29 + (t28 + (t27 + (t258 - (s1 * 10.178770321742654)))));
    let t261 = 8.881784197001252e-16 * (t0 * x0_dot);
    let t262 = 8.881784197001252e-16 * (t4 * y0_dot);
    let t263 = t261 + t262;
    let t264 = t236 + (t69 - t47);
    let t265 = q31_dot * t264;
    let t266 = t239 + (t70 - t53);
    let t267 = q32_dot * t266;
    let t268 = t242 + (t71 - t59);
    let t269 = q33_dot * t268;
    let t270 = t257
        + (t255 + (t253 + (t245 - t247 - t248 - t249 - t250 - t251 - t252) - t254)
            - t256);
    let t271 = t137 + (t29 + (t28 + (t27 + (t258 + (s1 * 8.881784197001252e-16)))));
    let t272 = t137 + (t29 + (t28 + (t27 + t258)));
    let t273 = t69 * q31_dot;
    let t274 = t70 * q32_dot;
    let t275 = t71 * q33_dot;
    let t276 = t19 * -1.5 - t137;
    let t277 = theta3_dot * t276;
    let t278 = 4.321518317554109 * (s2 * q21_dot);
    let t279 = -t276;
    let t280 = theta3_dot * t279;
    let t281 = t144 + t278;
    let t282 = c2 * t175;
    let t283 = 4.321518317554109 * t282;
    let t284 = t38 + (t37 - t36) - t283;
    let t285 = t38 - t36 - t283;
    let t286 = t19 * t164;
    let t287 = theta2_dot * t145 - t146;
    let t288 = 2.348975268118877 * t286;
    let t289 = theta2_dot * t147 - t148 + (1.3018076853321572 * t286);
    let t290 = theta2_dot * t149 - t150 + (0.7632758905983177 * t286);
    let t291 = q12 * 2.0;
    let t292 = q11 * 2.0;
    let t293 = q31 * 3.0;
    let t294 = q32 * 3.0;
    let t295 = q33 * 3.0;
    let t296 = t21 * (t291 - t292 + t293 - t294 + t295);
    let t297 = t19 * (1.5 + (t83 * t162 - (t84 * t162)));
    let t298 = 1.6 * (t162 * t181);
    let t299 = t215 - t192 - t298 - t296 - t297;
    let t300 = theta3_dot * t299;
    let t301 = t33 * 0.96;
    let t302 = s2 * 1.7999999999999998;
    let t303 = t21 * t293;
    let t304 = t21 * t294;
    let t305 = t21 * t295;
    let t306 = t34 * 2.4;
    let t307 = t35 * 2.4;
    let t308 = t21 * t292;
    let t309 = t21 * t291;
    let t310 = t215 - t296 - t297;
    let t311 = theta3_dot * t310;
    let t312 = t206
        + (t203
            + (t202
                + (t308 + (t306 + (t304 - t302 - t28 - t303 - t305) - t307) - t309
                    - t201)) - t204 - t205);
    let t313 = t219 - t87;
    let t314 = theta2_dot * t313;
    let t315 = -t313;
    let t316 = theta2_dot * t315;
    let t317 = 4.0 * t286;
    let t318 = theta2_dot * t114 + t317;
    let t319 = t1 * t109 + (t160 + t318);
    let t320 = theta2_dot * t112 - t317;
    let t321 = s3 * -0.8999999999999999
        - (c3
            * (q31 * 1.4093851608713261 + (q32 * 0.7810846111992943)
                + (q33 * 0.45796553435899057)));
    let t322 = theta3_dot * t321 + (t275 + (t274 + (t273 + (t36 * q21_dot))));
    let t323 = t167 - t169;
    let t324 = theta2_dot * t323;
    let t325 = t0 * 1.5;
    let t326 = 2.0 * (t0 * t164);
    let t327 = t171 - t173;
    let t328 = theta2_dot * t327;
    let t329 = t4 * 1.5;
    let t330 = 2.0 * (t4 * t164);
    let t331 = t84 + (t313 - t83);
    let t332 = t86 + t331;
    let t333 = -t332;
    let t334 = -t331;
    let t335 = t160 + (theta1_dot * t210 + (t318 + (theta0_dot * t178)));
    let t336 = t227 + (t224 - t226);
    let t337 = theta2_dot * t336;
    let t338 = 12.723462902178316 * q11_dot - (7.247288472001763 * q12_dot);
    let t339 = t0 * t338;
    let t340 = t0 * 10.274999999999999;
    let t341 = t230 - t232 - t233;
    let t342 = theta2_dot * t341;
    let t343 = t4 * t338;
    let t344 = t4 * 10.274999999999999;
    let t345 = q31 * 0.9395901072475509;
    let t346 = q32 * 0.5207230741328629;
    let t347 = q33 * 0.3053103562393271;
    let t348 = t181 * (t345 + t346 + t347);
    let t349 = q12 * 1.5;
    let t350 = q11 * 1.5;
    let t351 = q31 * 1.7617314510891577;
    let t352 = q32 * 0.9763557639991178;
    let t353 = q33 * 0.5724569179487382;
    let t354 = t21 * (t349 - t350 + t351 + t352 + t353);
    let t355 = t19 * (1.125 + (q11 * t136 - (q12 * t136)));
    let t356 = t321 - t246 - t348 - t354 - t355;
    let t357 = theta3_dot * t356;
    let t358 = q21_dot * (-t284);
    let t359 = 8.16 * t34;
    let t360 = t33 * 3.264;
    let t361 = s2 * 6.119999999999999;
    let t362 = 1.7286073270216438 * (q21 * t41);
    let t363 = t181 * t345;
    let t364 = t181 * t346;
    let t365 = t181 * t347;
    let t366 = t20 * 3.2411387381655823;
    let t367 = t21 * t351;
    let t368 = t21 * t352;
    let t369 = t21 * t353;
    let t370 = 8.16 * t35;
    let t371 = 4.321518317554109 * (s2 * (q11 * q21));
    let t372 = 4.321518317554109 * (s2 * (q12 * q21));
    let t373 = t21 * t350;
    let t374 = t21 * t349;
    let t375 = t321 - t354 - t355;
    let t376 = theta3_dot * t375;
    let t377 = q21_dot * (-t285);
    let t378 = t257
        + (t255
            + (t253
                + (t373
                    + (t372
                        + (t359 - t361 - t247 - t366 - t367 - t368 - t369 - t370 - t371))
                    - t374 - t252) - t254) - t256);
    let t379 = -t139;
    let t380 = t379 - t26;
    let t381 = -t138;
    let t382 = t29 + (t27 - t276);
    let t383 = theta2_dot * t382;
    let t384 = 2.0 * (t4 * t175);
    let t385 = 2.0 * (t0 * t175);
    let t386 = 2.4 * t282 - t302 - t296 - t297;
    let t387 = t212
        + (t211 + (q12_dot * t331 + (q11_dot * t334 + (t311 + (theta2_dot * t386)))));
    let t388 = q11_dot * t315;
    let t389 = q12_dot * t313;
    let t390 = theta2_dot * (-t215);
    let t391 = q11_dot * t221;
    let t392 = q12_dot * t219;
    let t393 = q11 * 12.723462902178314 - (7.247288472001763 * q12);
    let t394 = t4 * t393;
    let t395 = t0 * t393;
    let t396 = theta2_dot * (-t321);
    let t397 = q11_dot * t279;
    let t398 = q12_dot * t276;
    let t399 = t45 * q31_dot + (t51 * q32_dot) + (t57 * q33_dot);
    let t400 = s1 * -1.2000000000000002 - t301 - t192 - (1.6 * (c1 * t175)) - t298;
    let t401 = t386 - t301 - t192 - t298;
    let t402 = theta2_dot * t401;
    let t403 = q11_dot * t333;
    let t404 = q12_dot * t332;
    let t405 = (-(s2 * (6.119999999999999 + (4.321518317554109 * (q21 * t175)))))
        - (c2 * (q12 * 8.16 - (q11 * 8.16) + (q21 * 3.2411387381655823))) - t354 - t355;
    let t406 = theta2_dot * t405;
    let t407 = q11_dot * t382;
    let t408 = -t382;
    let t409 = q12_dot * t408;
    let t410 = -t271;
    let t411 = theta2_dot * t408;
    let t412 = q11 * 10.178770321742652;
    let t413 = q12 * 5.79783077760141;
    let t414 = s1 * -8.22 - t360 - t246 - t362 - (c1 * (t412 - t413)) - t348;
    let t415 = t405 - t360 - t246 - t362 - t348;
    let t416 = theta2_dot * t415;
    let t417 = q12_dot * (-t380);
    h0[0][0] = 0.0;
    h0[0][1] = 0.0;
    h0[0][2] = t225
        + (t337
            + (theta1_dot * (t394 + (t336 - t340))
                + (theta0_dot * (t394 + (t336 - (c0 * 8.879999999999999) - t340))
                    - t229))) - t339 - t124;
    h0[0][3] = t1
        * (t228 - t340 + (t4 * q11 * 12.723462902178314)
            - (7.247288472001763 * (t4 * q12))) + (t225 + (t337 - t229) - t339 - t124);
    h0[0][4] = t6 * t228 + (t225 - t229 - t124);
    h0[0][5] = t9 * t129 - t124;
    h0[0][6] = t3 * 12.723462902178316;
    h0[0][7] = t2 * 7.247288472001763;
    h0[0][8] = (-(t5 * t6)) * 2.1607591587770547;
    h0[0][9] = t11 * 1.1744876340594386;
    h0[0][10] = t11 * 0.6509038426660786;
    h0[0][11] = t11 * 0.38163794529915884;
    h0[1][0] = 0.0;
    h0[1][1] = 0.0;
    h0[1][2] = t231
        + (t342
            + (theta1_dot * (t341 - t344 - t395)
                + (theta0_dot * (t341 - (s0 * 8.879999999999999) - t344 - t395) - t235)))
        - t343 - t130;
    h0[1][3] = t1
        * (t234 - t344 - (t0 * q11 * 12.723462902178314)
            + (7.247288472001763 * (t0 * q12))) + (t231 + (t342 - t235) - t343 - t130);
    h0[1][4] = t6 * t234 + (t231 - t235 - t130);
    h0[1][5] = t9 * t135 - t130;
    h0[1][6] = 12.723462902178316 * t13;
    h0[1][7] = 7.247288472001763 * t12;
    h0[1][8] = 2.1607591587770547 * (-(t6 * t7));
    h0[1][9] = 1.1744876340594386 * t16;
    h0[1][10] = 0.6509038426660786 * t16;
    h0[1][11] = 0.38163794529915884 * t16;
    h0[2][0] = t17;
    h0[2][1] = t18;
    h0[2][2] = t244
        + (t241
            + (t238
                + (t358
                    + (t417 + (q11_dot * t259 + (t357 + (theta1_dot * t414 + t416)))))));
    h0[2][3] = t1
        * (c1 * t413 - (s1 * 8.22) - t360 - t246 - (c1 * t412) - t362 - t363 - t364
            - t365)
        + (q11_dot * t260 + (t244 + (t241 + (t238 + (t358 + (t417 + (t357 + t416)))))));
    h0[2][4] = t6
        * (t257
            + (t255
                + (t253
                    + (t359 - t360 - t361 - t246 - t247 - t362 - t363 - t364 - t365
                        - t366 - t367 - t368 - t369 - t370 - t371 + t372 + t373 - t374
                        - t252) - t254) - t256))
        + (t244 + (t241 + (t238 + (t357 + t358))));
    h0[2][5] = t9
        * (t245 - t246 - t247 - (0.9395901072475509 * t182) - (0.5207230741328629 * t183)
            - (0.3053103562393271 * t184) - t248 - t249 - t250 - t251 - t252 + t253
            - t254 + t255 - t256 + t257) + (t244 + (t238 + t241));
    h0[2][6] = theta1_dot * t260 + (theta0_dot * t259 + t263);
    h0[2][7] = t1 * (t25 + t26 - t27 - t28 - t29 - t30 - t31 - t32);
    h0[2][8] = t6 * (t36 - t37 - t38 + t39 - t40);
    h0[2][9] = t9 * (t45 - t46 - t47 - t48 + t49 - t50);
    h0[2][10] = t9 * (t51 - t52 - t53 - t54 + t55 - t56);
    h0[2][11] = t9 * (t57 - t58 - t59 - t60 + t61 - t62);
    h0[3][0] = t17;
    h0[3][1] = t18;
    h0[3][2] = t269
        + (t267
            + (t265
                + (t377
                    + (t138 * q12_dot
                        + (q11_dot * t271
                            + (t376 + (t406 + (theta0_dot * (-t414)))))))));
    h0[3][3] = t139 * q12_dot
        + (q11_dot * t272 + (t269 + (t267 + (t265 + (t377 + (t376 + t406))))));
    h0[3][4] = t6 * t378 + (t269 + (t267 + (t265 + (t376 + t377))));
    h0[3][5] = t9 * t270 + (t269 + (t265 + t267));
    h0[3][6] = theta1_dot * t272 + (t263 + (theta0_dot * t271));
    h0[3][7] = theta0_dot * t138 + (theta1_dot * t139);
    h0[3][8] = t6 * t63;
    h0[3][9] = t9 * t64;
    h0[3][10] = t9 * t65;
    h0[3][11] = t9 * t66;
    h0[4][0] = 0.0;
    h0[4][1] = 0.0;
    h0[4][2] = t409 + (t407 + (theta1_dot * (-t405) + (t322 + (theta0_dot * (-t415)))));
    h0[4][3] = t1 * (-t378) + (t409 + (t322 + t407));
    h0[4][4] = t322;
    h0[4][5] = t9 * (-t143) + (t275 + (t273 + t274));
    h0[4][6] = t1 * t67;
    h0[4][7] = t1 * t68;
    h0[4][8] = t6 * t36;
    h0[4][9] = t9 * t69;
    h0[4][10] = t9 * t70;
    h0[4][11] = t9 * t71;
    h0[5][0] = 0.0;
    h0[5][1] = 0.0;
    h0[5][2] = t398
        + (t397 + (t396 + (theta1_dot * (-t375) + (t399 + (theta0_dot * (-t356))))));
    h0[5][3] = t1 * (-t270) + (t398 + (t397 + (t396 + t399)));
    h0[5][4] = t72 + (t6 * t143);
    h0[5][5] = t72;
    h0[5][6] = t1 * t73;
    h0[5][7] = t1 * t74;
    h0[5][8] = 0.0;
    h0[5][9] = t9 * t45;
    h0[5][10] = t9 * t51;
    h0[5][11] = t9 * t57;
    h0[6][0] = t3 * 8.881784197001252e-16;
    h0[6][1] = t13 * 8.881784197001252e-16;
    h0[6][2] = t277
        + (t411 + (theta1_dot * t410 + (theta0_dot * (-t259) - t261 - t262 - t278)))
        - t144;
    h0[6][3] = theta1_dot * (-t272)
        + (theta0_dot * t410 + (t277 + (t411 - t261 - t262 - t278) - t144));
    h0[6][4] = t6 * t68 + (t277 - t278 - t144);
    h0[6][5] = t9 * t74 - t144;
    h0[6][6] = 0.0;
    h0[6][7] = 0.0;
    h0[6][8] = 4.321518317554109 * (-t75);
    h0[6][9] = 2.348975268118877 * t77;
    h0[6][10] = 1.3018076853321572 * t77;
    h0[6][11] = 0.7632758905983177 * t77;
    h0[7][0] = 0.0;
    h0[7][1] = 0.0;
    h0[7][2] = t280 + (t383 + (theta1_dot * t381 + (t281 + (theta0_dot * t380))));
    h0[7][3] = theta1_dot * t379 + (theta0_dot * t381 + (t280 + (t281 + t383)));
    h0[7][4] = t6 * t67 + (t280 + t281);
    h0[7][5] = t144 + (t9 * t73);
    h0[7][6] = 0.0;
    h0[7][7] = 0.0;
    h0[7][8] = 4.321518317554109 * t75;
    h0[7][9] = 2.348975268118877 * t76;
    h0[7][10] = 1.3018076853321572 * t76;
    h0[7][11] = 0.7632758905983177 * t76;
    h0[8][0] = 0.0;
    h0[8][1] = 0.0;
    h0[8][2] = t165 + (theta1_dot * t285 + (theta0_dot * t284 - t166));
    h0[8][3] = t1 * (-t63) + (t165 - t166);
    h0[8][4] = 2.4 * (-(t6 * q21));
    h0[8][5] = 0.0;
    h0[8][6] = 4.321518317554109 * t78;
    h0[8][7] = 4.321518317554109 * (-t78);
    h0[8][8] = 0.0;
    h0[8][9] = 0.0;
    h0[8][10] = 0.0;
    h0[8][11] = 0.0;
    h0[9][0] = 0.0;
    h0[9][1] = 0.0;
    h0[9][2] = t288 + (theta1_dot * (-t264) + (t287 + (theta0_dot * (-t237))));
    h0[9][3] = t1 * (-t64) + (t287 + t288);
    h0[9][4] = t6 * t145 - t146;
    h0[9][5] = 1.5 * (-(t9 * q31));
    h0[9][6] = 2.348975268118877 * t79;
    h0[9][7] = 2.348975268118877 * t80;
    h0[9][8] = 0.0;
    h0[9][9] = 0.0;
    h0[9][10] = 0.0;
    h0[9][11] = 0.0;
    h0[10][0] = 0.0;
    h0[10][1] = 0.0;
    h0[10][2] = theta1_dot * (-t266) + (t289 + (theta0_dot * (-t240)));
    h0[10][3] = t1 * (-t65) + t289;
    h0[10][4] = t6 * t147 - t148;
    h0[10][5] = 1.5 * (-(t9 * q32));
    h0[10][6] = 1.3018076853321572 * t79;
    h0[10][7] = 1.3018076853321572 * t80;
    h0[10][8] = 0.0;
    h0[10][9] = 0.0;
    h0[10][10] = 0.0;
    h0[10][11] = 0.0;
    h0[11][0] = 0.0;
    h0[11][1] = 0.0;
    h0[11][2] = theta1_dot * (-t268) + (t290 + (theta0_dot * (-t243)));
    h0[11][3] = t1 * (-t66) + t290;
    h0[11][4] = t6 * t149 - t150;
    h0[11][5] = 1.5 * (-(t9 * q33));
    h0[11][6] = 0.7632758905983177 * t79;
    h0[11][7] = 0.7632758905983177 * t80;
    h0[11][8] = 0.0;
    h0[11][9] = 0.0;
    h0[11][10] = 0.0;
    h0[11][11] = 0.0;
    ch[0][0] = 0.0;
    ch[0][1] = 0.0;
    ch[0][2] = t168
        + (t324
            + (theta0_dot * (t323 - (c0 * 0.8) - t325 + t384)
                + (theta1_dot * (t384 + (t323 - t325))))) - t326 - t153;
    ch[0][3] = t1 * (t170 - t325 + (t4 * t292) - (t4 * t291))
        + (t168 + t324 - t326 - t153);
    ch[0][4] = t6 * t170 + (t168 - t153);
    ch[0][5] = t9 * t152 - t153;
    ch[0][6] = t3 * 2.0;
    ch[0][7] = t2 * 2.0;
    ch[0][8] = 0.0;
    ch[0][9] = t81;
    ch[0][10] = t10 * 2.0;
    ch[0][11] = t81;
    ch[1][0] = 0.0;
    ch[1][1] = 0.0;
    ch[1][2] = t172
        + (t328
            + (theta0_dot * (t327 - (s0 * 0.8) - t329 - t385)
                + (theta1_dot * (t327 - t329 - t385)))) - t330 - t155;
    ch[1][3] = t1 * (t174 - t329 - (t0 * t292) + (t0 * t291))
        + (t172 + t328 - t330 - t155);
    ch[1][4] = t6 * t174 + (t172 - t155);
    ch[1][5] = t9 * t154 - t155;
    ch[1][6] = t13 * 2.0;
    ch[1][7] = t12 * 2.0;
    ch[1][8] = 0.0;
    ch[1][9] = t82;
    ch[1][10] = t15 * 2.0;
    ch[1][11] = t82;
    ch[2][0] = 0.0;
    ch[2][1] = 0.0;
    ch[2][2] = t180 + (t179 + (t404 + (t403 + (t300 + (theta1_dot * t400 + t402)))));
    ch[2][3] = t1
        * (t191
            + (1.6 * (c1 * q12) - (s1 * 1.2000000000000002) - t301 - t192
                - (1.6 * (c1 * q11)) - t194) - t195)
        + (t180 + (t179 + (t404 + (t403 + (t300 + t402)))));
    ch[2][4] = t6
        * (t206
            + (t203
                + (t202
                    + (t191 - t301 - t302 - t192 - t28 - t194 - t195 - t303 + t304 - t305
                        + t306 - t307 + t308 - t309 - t201)) - t204 - t205))
        + (t180 + (t179 + t300));
    ch[2][5] = t9
        * (t191 - t192 - t28 - t193 - t194 - t195 - t196 + t197 - t198 + t199 - t200
            - t201 + t202 + t203 - t204 - t205 + t206 - t207 + t208 - t209)
        + (t179 + t180);
    ch[2][6] = t1 * t89;
    ch[2][7] = t1 * (-t89);
    ch[2][8] = 0.0;
    ch[2][9] = t100;
    ch[2][10] = t9 * (-t99);
    ch[2][11] = t100;
    ch[3][0] = 0.0;
    ch[3][1] = 0.0;
    ch[3][2] = t387 + (theta0_dot * (-t400));
    ch[3][3] = t387;
    ch[3][4] = t6 * t312 + (t212 + (t211 + t311));
    ch[3][5] = t9 * t213 + (t211 + t212);
    ch[3][6] = t105;
    ch[3][7] = t106;
    ch[3][8] = 0.0;
    ch[3][9] = t108;
    ch[3][10] = t9 * t109;
    ch[3][11] = t108;
    ch[4][0] = 0.0;
    ch[4][1] = 0.0;
    ch[4][2] = t389 + (t388 + (theta1_dot * (-t386) + (t217 + (theta0_dot * (-t401)))));
    ch[4][3] = t1 * (-t312) + (t389 + (t217 + t388));
    ch[4][4] = t217;
    ch[4][5] = t9 * t218 + (t214 + t216);
    ch[4][6] = t1 * t110;
    ch[4][7] = t1 * t111;
    ch[4][8] = 0.0;
    ch[4][9] = t113;
    ch[4][10] = t9 * t114;
    ch[4][11] = t113;
    ch[5][0] = 0.0;
    ch[5][1] = 0.0;
    ch[5][2] = t392
        + (t391 + (t390 + (theta1_dot * (-t310) + (t158 + (theta0_dot * (-t299))))));
    ch[5][3] = t1 * (-t213) + (t392 + (t391 + (t158 + t390)));
    ch[5][4] = t158 + (t6 * (-t218));
    ch[5][5] = t158;
    ch[5][6] = t1 * t115;
    ch[5][7] = t1 * t116;
    ch[5][8] = 0.0;
    ch[5][9] = t117;
    ch[5][10] = t118;
    ch[5][11] = t117;
    ch[6][0] = 0.0;
    ch[6][1] = 0.0;
    ch[6][2] = t220 + (t314 + (theta0_dot * t332 + (theta1_dot * t331))) - t159;
    ch[6][3] = t220 + (t106 + t314) - t159;
    ch[6][4] = t6 * t111 + (t220 - t159);
    ch[6][5] = t9 * t116 - t159;
    ch[6][6] = 0.0;
    ch[6][7] = 0.0;
    ch[6][8] = 0.0;
    ch[6][9] = t119;
    ch[6][10] = t120;
    ch[6][11] = t119;
    ch[7][0] = 0.0;
    ch[7][1] = 0.0;
    ch[7][2] = t222 + (t316 + (theta1_dot * t334 + (t159 + (theta0_dot * t333))));
    ch[7][3] = t222 + (t316 + (t105 + t159));
    ch[7][4] = t6 * t110 + (t159 + t222);
    ch[7][5] = t159 + (t9 * t115);
    ch[7][6] = 0.0;
    ch[7][7] = 0.0;
    ch[7][8] = 0.0;
    ch[7][9] = t120;
    ch[7][10] = t119;
    ch[7][11] = t120;
    ch[8][0] = 0.0;
    ch[8][1] = 0.0;
    ch[8][2] = 0.0;
    ch[8][3] = 0.0;
    ch[8][4] = 0.0;
    ch[8][5] = 0.0;
    ch[8][6] = 0.0;
    ch[8][7] = 0.0;
    ch[8][8] = 0.0;
    ch[8][9] = 0.0;
    ch[8][10] = 0.0;
    ch[8][11] = 0.0;
    ch[9][0] = 0.0;
    ch[9][1] = 0.0;
    ch[9][2] = t335;
    ch[9][3] = t319;
    ch[9][4] = t161;
    ch[9][5] = t118;
    ch[9][6] = t121;
    ch[9][7] = t122;
    ch[9][8] = 0.0;
    ch[9][9] = 0.0;
    ch[9][10] = 0.0;
    ch[9][11] = 0.0;
    ch[10][0] = 0.0;
    ch[10][1] = 0.0;
    ch[10][2] = t163 + (theta1_dot * (-t210) + (t320 + (theta0_dot * (-t178))));
    ch[10][3] = t1 * t107 + (t163 + t320);
    ch[10][4] = t6 * t112 + t163;
    ch[10][5] = t117;
    ch[10][6] = t122;
    ch[10][7] = t121;
    ch[10][8] = 0.0;
    ch[10][9] = 0.0;
    ch[10][10] = 0.0;
    ch[10][11] = 0.0;
    ch[11][0] = 0.0;
    ch[11][1] = 0.0;
    ch[11][2] = t335;
    ch[11][3] = t319;
    ch[11][4] = t161;
    ch[11][5] = t118;
    ch[11][6] = t121;
    ch[11][7] = t122;
    ch[11][8] = 0.0;
    ch[11][9] = 0.0;
    ch[11][10] = 0.0;
    ch[11][11] = 0.0;
}

/// Coriolis and centrifugal forces split by payload mass: H·ζ̇ = h0v + m·chv, without forming H.
pub fn coriolis_forces(
    zeta: &[f64; DOF],
    zeta_dot: &[f64; DOF],
    trig: &Trig,
    h0v: &mut [f64; DOF],
    chv: &mut [f64; DOF],
) {
    let q21 = zeta[8];
    let theta2_dot = zeta_dot[4];
    let theta1_dot = zeta_dot[3];
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t0 = q11 - q12;
    let t1 = c2 * t0;
    let t2 = q21 * 2.4;
    let t3 = s2 * 3.2411387381655823 - t2 - (t1 * 4.321518317554109);
    let q11_dot = zeta_dot[6];
    let q12_dot = zeta_dot[7];
    let t4 = q11_dot - q12_dot;
    let t5 = s2 * t4 * 8.643036635108219;
    let theta0_dot = zeta_dot[2];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t6 = c2 * s1 + (s2 * c1);
    let t7 = q21 * 4.8;
    let t8 = s2 * 6.482277476331165 - t7 - (t1 * 8.643036635108219);
    let theta3_dot = zeta_dot[5];
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let t9 = c1 * s0 + (s1 * c0);
    let t10 = c1 * c0 - (s1 * s0);
    let t11 = c2 * t9 + (s2 * t10);
    let t12 = c2 * t10 - (s2 * t9);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t13 = t12 * c3 - (t11 * s3);
    let q31_dot = zeta_dot[9];
    let q32_dot = zeta_dot[10];
    let q33_dot = zeta_dot[11];
    let t14 = q31_dot * 2.348975268118877 + (q32_dot * 1.3018076853321572)
        + (q33_dot * 0.7632758905983177);
    let t15 = t13 * t14;
    let t16 = t11 * c3 + (t12 * s3);
    let q31 = zeta[9];
    let q32 = zeta[10];
    let q33 = zeta[11];
    let t17 = q31 * 1.1744876340594386 + (q32 * 0.6509038426660786)
        + (q33 * 0.38163794529915884);
    let t18 = t13 * 0.75 - (t16 * t17);
    let q21_dot = zeta_dot[8];
    let t19 = 2.348975268118877 * q31 + (1.3018076853321572 * q32)
        + (0.7632758905983177 * q33);
    let t20 = t13 * 1.5 - (t16 * t19);
    let t21 = theta3_dot * t20;
    let t22 = q21 * t11;
    let t23 = t18 + (t12 * 4.08) - (t22 * 2.1607591587770547);
    let t24 = 4.321518317554109 * (t12 * q21_dot);
    let t25 = q11_dot * 25.44692580435663 - (q12_dot * 14.494576944003526);
    let t26 = t20 + (t12 * 8.16) - (4.321518317554109 * t22);
    let t27 = q11 * 12.723462902178314 - (q12 * 7.247288472001763);
    let t28 = t23 + (t10 * 10.274999999999999) - (t9 * t27);
    let t29 = theta2_dot * t26 + (t21 + (t15 + (t24 + (t10 * t25))));
    let t30 = q11 * 25.446925804356628 - (q12 * 14.494576944003526);
    let t31 = t14 * t16;
    let t32 = t13 * t17 + (t16 * 0.75);
    let t33 = t13 * t19 + (t16 * 1.5);
    let t34 = theta3_dot * t33;
    let t35 = q21 * t12;
    let t36 = t32 + (t11 * 4.08) + (2.1607591587770547 * t35);
    let t37 = 4.321518317554109 * (t11 * q21_dot);
    let t38 = t33 + (t11 * 8.16) + (4.321518317554109 * t35);
    let t39 = t10 * t27 + (t36 + (t9 * 10.274999999999999));
    let t40 = theta2_dot * t38 + (t34 + (t31 + (t37 + (t9 * t25))));
    let t41 = q33 * 3.0;
    let t42 = t41 - (s3 * 0.9159310687179811);
    let t43 = q33_dot * t42;
    let t44 = q32 * 3.0;
    let t45 = t44 - (s3 * 1.5621692223985886);
    let t46 = q32_dot * t45;
    let t47 = q31 * 3.0;
    let t48 = t47 - (s3 * 2.8187703217426523);
    let t49 = q31_dot * t48;
    let t50 = t49 + (t46 + (t43 + (t7 * q21_dot)));
    let t51 = c3
        * (q31 * 1.4093851608713261 + (q32 * 0.7810846111992943)
            + (q33 * 0.45796553435899057)) + (s3 * 0.8999999999999999);
    let t52 = c3
        * (q31 * 2.8187703217426523 + (q32 * 1.5621692223985886)
            + (q33 * 0.9159310687179811)) + (s3 * 1.7999999999999998);
    let t53 = theta2_dot * t52;
    let t54 = q21 * t0;
    let t55 = c2 * c3 - (s2 * s3);
    let t56 = t55
        * (q12 * 1.5 - (q11 * 1.5) + (q31 * 1.7617314510891577)
            + (q32 * 0.9763557639991178) + (q33 * 0.5724569179487382));
    let t57 = s2 * c3 + (c2 * s3);
    let t58 = t57 * (1.125 + (q11 * t19 - (q12 * t19)));
    let t59 = t58
        + (t56
            + (s2 * (6.119999999999999 + (4.321518317554109 * t54))
                + (c2 * (q12 * 8.16 - (q11 * 8.16) + (q21 * 3.2411387381655823)))));
    let t60 = theta3_dot * t52;
    let t61 = q21 * c2;
    let t62 = q31 * 4.697950536237754 + (q32 * 2.6036153706643144)
        + (q33 * 1.5265517811966354);
    let t63 = t55 * t62;
    let t64 = 3.0 * t57;
    let t65 = t63 + (s2 * 16.32 + t64 + (8.643036635108219 * t61));
    let t66 = q12_dot * t65;
    let t67 = q11_dot * t65;
    let t68 = c2 * c1 - (s2 * s1);
    let t69 = t6 * c3 + (s3 * t68);
    let t70 = q21 * t68;
    let t71 = c3 * t68 - (t6 * s3);
    let t72 = t71
        * (q31 * 0.9395901072475509 + (q32 * 0.5207230741328629)
            + (q33 * 0.3053103562393271));
    let t73 = t6 * 3.264;
    let t74 = t69 * 0.6000000000000001;
    let t75 = 1.7286073270216438 * t70;
    let t76 = t72 + (t59 + t73 + t74 + t75);
    let t77 = t55
        * (q12 * 3.0 - (q11 * 3.0) + (q31 * 3.5234629021783155)
            + (q32 * 1.9527115279982357) + (q33 * 1.1449138358974764));
    let t78 = t57 * (2.25 + (q11 * t62 - (q12 * t62)));
    let t79 = t78
        + (t77
            + (s2 * (12.239999999999998 + (8.643036635108219 * t54))
                + (c2 * (q12 * 16.32 - (q11 * 16.32) + (q21 * 6.482277476331165)))));
    let t80 = theta1_dot * t79;
    let t81 = 3.0 * (q33_dot * q33 + (q31_dot * q31 + (q32_dot * q32)));
    let t82 = t58 + (t51 + t56);
    let t83 = t63 + t64;
    let t84 = q12_dot * t83;
    let t85 = q11_dot * t83;
    let t86 = t72 + (t74 + t82);
    let t87 = t78 + (t52 + t77);
    let t88 = theta1_dot * t87;
    let t89 = t19 * t55 + (1.5 * t57);
    let t90 = t57
        * (q31_dot * 4.697950536237754 + (q32_dot * 2.6036153706643144)
            + (q33_dot * 1.5265517811966354));
    let t91 = theta3_dot * (theta3_dot * t89 + t90);
    let t92 = t89 + (s2 * 8.16) + (4.321518317554109 * t61);
    let t93 = theta3_dot * t83;
    let t94 = 8.643036635108219 * (s2 * q21_dot);
    let t95 = theta2_dot * (t93 + (t90 + (theta2_dot * t92 + t94)));
    let x0_dot = zeta_dot[0];
    let t96 = t10 * x0_dot;
    let y0_dot = zeta_dot[1];
    let t97 = t9 * y0_dot;
    let t98 = t92 + (q11 * 22.9) - (q12 * 18.4);
    let t99 = theta2_dot * t65;
    let t100 = t94 + (t96 * 1.7763568394002505e-15 + (t97 * 1.7763568394002505e-15));
    let t101 = t65 + (q11 * 45.8) - (q12 * 36.8);
    let t102 = t101 + (s1 * 1.7763568394002505e-15);
    let t103 = t92 + (q11 * 18.4) - (q12 * 22.9);
    let t104 = t65 + (q11 * 36.8) - (q12 * 45.8);
    let t105 = t104 + (s1 * 8.881784197001252e-16);
    let t106 = theta3_dot * theta3_dot;
    let t107 = q31 * 1.5;
    let t108 = s3 * 1.4093851608713261 - t107;
    let t109 = theta3_dot * t47;
    let t110 = t0 * t55;
    let t111 = t108 + (1.7617314510891577 * t57) - (2.348975268118877 * t110);
    let t112 = t4 * t57;
    let t113 = theta2_dot * (-t48);
    let t114 = 4.697950536237754 * t112;
    let t115 = t57 * 3.5234629021783155 - t48 - (4.697950536237754 * t110);
    let t116 = q32 * 1.5;
    let t117 = s3 * 0.7810846111992943 - t116;
    let t118 = theta3_dot * t44;
    let t119 = t117 + (0.9763557639991178 * t57) - (1.3018076853321572 * t110);
    let t120 = theta2_dot * (-t45);
    let t121 = 2.6036153706643144 * t112 - t118;
    let t122 = t57 * 1.9527115279982357 - t45 - (2.6036153706643144 * t110);
    let t123 = q33 * 1.5;
    let t124 = s3 * 0.45796553435899057 - t123;
    let t125 = theta3_dot * t41;
    let t126 = t124 + (0.5724569179487382 * t57) - (0.7632758905983177 * t110);
    let t127 = theta2_dot * (-t42);
    let t128 = 1.5265517811966354 * t112 - t125;
    let t129 = t57 * 1.1449138358974764 - t42 - (1.5265517811966354 * t110);
    let t130 = q33_dot + (q31_dot - q32_dot);
    let t131 = t13 * t130;
    let t132 = q33 + (q31 - q32);
    let t133 = t16 * t132;
    let t134 = t13 - (t133 * 2.0);
    let t135 = t131 * 4.0;
    let t136 = t13 * 2.0;
    let t137 = t136 - (t133 * 4.0);
    let t138 = theta3_dot * t137;
    let t139 = t134 + (t12 * 1.2);
    let t140 = t137 + (2.4 * t12);
    let t141 = t0 * t9;
    let t142 = t139 + (t10 * 1.5) - (2.0 * t141);
    let t143 = theta2_dot * t140 + (t138 + (4.0 * (t131 + (t4 * t10))));
    let t144 = t16 * t130;
    let t145 = t16 + (t132 * t136);
    let t146 = 4.0 * t144;
    let t147 = t16 * 2.0 + (4.0 * (t13 * t132));
    let t148 = theta3_dot * t147;
    let t149 = t145 + (t11 * 1.2);
    let t150 = t147 + (2.4 * t11);
    let t151 = t0 * t10;
    let t152 = t149 + (t9 * 1.5) + (2.0 * t151);
    let t153 = theta2_dot * t150 + (t148 + (4.0 * (t144 + (t4 * t9))));
    let t154 = q31 * 8.0 - (q32 * 8.0) + (q33 * 8.0);
    let t155 = t57 * 6.0;
    let t156 = 4.8 * s3;
    let t157 = t110 * 8.0;
    let t158 = t154 - (t69 * 3.2) - t155 - t156 + t157;
    let t159 = q33_dot * t158;
    let t160 = q32_dot * (-t158);
    let t161 = q31_dot * t158;
    let t162 = t55 * t132;
    let t163 = q11 * 8.0;
    let t164 = q12 * 8.0;
    let t165 = t163 - t164;
    let t166 = s2 * 4.8;
    let t167 = t57 * 4.0;
    let t168 = 8.0 * t162;
    let t169 = t165 - (s1 * 3.2) + t166 + t167 + t168;
    let t170 = q11_dot * t169 + (t161 + (t159 + t160) - (q12_dot * t169));
    let t171 = t0 * c1;
    let t172 = t71 * t132;
    let t173 = t6 * 0.96;
    let t174 = t69 * 0.8;
    let t175 = t172 * 1.6;
    let t176 = s1 * 1.2000000000000002 + t173 + t174 + (t171 * 1.6) + t175;
    let t177 = t6 * 1.92;
    let t178 = t69 * 1.6;
    let t179 = 3.2 * t172;
    let t180 = t55 * (t41 + (t47 + (q12 * 2.0 - (q11 * 2.0)) - t44));
    let t181 = t57 * (1.5 + (4.0 * (q11 * t132) - (4.0 * (q12 * t132))));
    let t182 = c3 * t132;
    let t183 = s3 * 1.2;
    let t184 = 2.4 * t182;
    let t185 = t181 + (t180 + (t175 + (t174 + t183))) + t184;
    let t186 = q12 * 4.0;
    let t187 = q11 * 4.0;
    let t188 = t55 * (t186 - t187 + (q31 * 6.0) - (q32 * 6.0) + (q33 * 6.0));
    let t189 = t57 * (3.0 + (t132 * t163 - (t132 * t164)));
    let t190 = 2.4 * s3;
    let t191 = 4.8 * t182;
    let t192 = t189 + (t188 + (t179 + (t178 + t190))) + t191;
    let t193 = s2 * 1.7999999999999998;
    let t194 = t1 * 2.4;
    let t195 = t181 + (t180 + (t175 + (t174 + (t173 + t193) - t194)));
    let t196 = s2 * 3.5999999999999996;
    let t197 = t1 * 4.8;
    let t198 = t189 + (t188 + (t179 + (t178 + (t177 + t196) - t197)));
    let t199 = t157 + (t154 - t155 - t156);
    let t200 = q33_dot * t199;
    let t201 = -t199;
    let t202 = q32_dot * t201;
    let t203 = q31_dot * t199;
    let t204 = t168 + (t167 + (t165 + t166));
    let t205 = q11_dot * t204 + (t203 + (t200 + t202) - (q12_dot * t204));
    let t206 = t181 + (t180 + (t193 - t194));
    let t207 = t189 + (t188 + (t196 - t197));
    let t208 = theta1_dot * t207;
    let t209 = t184 + (t181 + (t180 + t183));
    let t210 = t191 + (t189 + (t188 + t190));
    let t211 = theta1_dot * t210;
    let t212 = t154 - t156;
    let t213 = -t212;
    let t214 = q31_dot * t212 + (q33_dot * t212 + (q32_dot * t213));
    let t215 = t183 + t184;
    let t216 = t190 + t191;
    let t217 = theta2_dot * t216;
    let t218 = theta3_dot * t216;
    let t219 = t168 + (t166 + t167);
    let t220 = q12_dot * t219;
    let t221 = q11_dot * t219;
    let t222 = 8.0 * (q31_dot * t132 + (q32_dot * (-t132) + (q33_dot * t132)));
    let t223 = t167 + t168;
    let t224 = q12_dot * t223;
    let t225 = q11_dot * t223;
    let t226 = t57 * 2.0 + (4.0 * t162);
    let t227 = 8.0 * (t57 * t130);
    let t228 = t226 + (s2 * 2.4);
    let t229 = theta3_dot * t223;
    let t230 = t187 + t228 - t186;
    let t231 = theta2_dot * t219;
    let t232 = (-(theta3_dot * (theta3_dot * t226 + t227)))
        - (theta2_dot * (t229 + (t227 + (theta2_dot * t228))))
        - (theta1_dot * (t231 + (t229 + (t227 + (theta1_dot * t230)))))
        - (theta0_dot
            * (theta1_dot * t204
                + (t231 + (t229 + (t227 - (theta0_dot * (s1 * 1.6 - t230)))))));
    let t233 = t106 * t132;
    let t234 = t190 + (q32 * 4.0 - (q31 * 4.0) - (q33 * 4.0));
    let t235 = theta3_dot * t132;
    let t236 = theta2_dot * (theta2_dot * t234 + (8.0 * (-t235)));
    let t237 = t64 + t234 - (t110 * 4.0);
    let t238 = theta2_dot * t213;
    let t239 = 8.0 * (t112 - t235);
    let t240 = theta1_dot * (t238 + (theta1_dot * t237 + t239));
    let t241 = theta0_dot
        * (theta1_dot * t201 + (t238 + (t239 + (theta0_dot * (t178 + t237)))));
    let t242 = t241 + (t240 + (t236 + (4.0 * (-t233))));
    let t243 = -t129;
    let t244 = q33_dot * (t243 - (t69 * 0.6106207124786542));
    let t245 = -t122;
    let t246 = q32_dot * (t245 - (t69 * 1.0414461482657258));
    let t247 = -t115;
    let t248 = q31_dot * (t247 - (t69 * 1.8791802144951018));
    let t249 = -t8;
    let t250 = q21_dot * (t249 - (t6 * 3.4572146540432875));
    let t251 = t71
        * (q31 * 1.8791802144951018 + (q32 * 1.0414461482657258)
            + (q33 * 0.6106207124786542));
    let t252 = t69 * 1.2000000000000002;
    let t253 = theta3_dot * (t251 + (t87 + t252));
    let t254 = q12_dot * (t104 - (s1 * 11.59566155520282));
    let t255 = t72
        + (c1 * (q11 * 10.178770321742652 - (q12 * 5.79783077760141))
            + (t75 + (t74 + (t73 + (s1 * 8.22)))));
    let t256 = t6 * 6.528;
    let t257 = t70 * 3.4572146540432875;
    let t258 = t253 - t250 - t244 - t246 - t248;
    let t259 = t251 + (t257 + (t252 + (t79 + t256)));
    let t260 = 1.7763568394002505e-15 * (q11_dot * (t96 + t97));
    let t261 = q21_dot * t249;
    let t262 = q33_dot * t243;
    let t263 = q32_dot * t245;
    let t264 = q31_dot * t247;
    h0v[0] = (-(theta3_dot * (t15 + (theta3_dot * t18))))
        - (theta2_dot * (theta2_dot * t23 + (t21 + (t15 + t24))))
        - (theta1_dot * (theta1_dot * t28 + t29))
        - (theta0_dot
            * (theta0_dot * (t28 + (c0 * 8.879999999999999))
                + (t29
                    + (theta1_dot * (t26 + (t10 * 20.549999999999997) - (t9 * t30))))));
    h0v[1] = (-(theta3_dot * (t31 + (theta3_dot * t32))))
        - (theta2_dot * (theta2_dot * t36 + (t34 + (t31 + t37))))
        - (theta1_dot * (theta1_dot * t39 + t40))
        - (theta0_dot
            * (theta0_dot * (t39 + (s0 * 8.879999999999999))
                + (t40
                    + (theta1_dot * (t10 * t30 + (t38 + (t9 * 20.549999999999997)))))));
    h0v[2] = theta0_dot
        * (q11_dot * (t101 - (s1 * 20.357540643485304))
            + (t248 + (t246 + (t244 + t250)) - t253 - t254))
        + (theta3_dot * (t248 + (t244 + t246) - (theta3_dot * t86)) + t260)
        - (theta1_dot
            * (theta0_dot
                * (t251
                    + (c1 * (q11 * 20.357540643485304 - (q12 * 11.59566155520282))
                        + (t252 + (s1 * 16.44 + t256) + t257)))
                + (theta1_dot * t255
                    + (t254 + t258 - (q11_dot * (t101 - (s1 * 20.357540643485308)))))))
        - (theta2_dot
            * (theta0_dot * t259 + (theta1_dot * t259 + (t258 + (theta2_dot * t76)))));
    h0v[3] = theta0_dot
        * (q11_dot * t102
            + (t264 + (t263 + (t262 + (t261 + (theta0_dot * t255)))) - (q12_dot * t105)))
        + (t260
            + (theta1_dot
                * (q11_dot * t101 + (t264 + (t263 + (t261 + t262)) - (q12_dot * t104)))))
        - (theta3_dot
            * (theta0_dot * t87 + (t88 + (theta3_dot * t82 - t262 - t263 - t264))))
        - (theta2_dot
            * (theta0_dot * t79
                + (t80
                    + (theta2_dot * t59
                        + (theta3_dot * t87 - t261 - t262 - t263 - t264)))));
    h0v[4] = theta0_dot * (t67 + (t80 + (t50 + (theta0_dot * t76)) - t60 - t66))
        + (theta1_dot * (t67 + (t50 + (theta1_dot * t59) - t60 - t66))
            + (theta2_dot * t50
                - (theta3_dot * (t53 + (theta3_dot * t51 - t43 - t46 - t49)))));
    h0v[5] = theta0_dot * (t85 + (t53 + (t88 + (t81 + (theta0_dot * t86))) - t84))
        + (theta1_dot * (t85 + (t53 + (t81 + (theta1_dot * t82)) - t84))
            + (theta2_dot * (theta2_dot * t51 + t81) + (theta3_dot * t81)));
    h0v[6] = (-t91) - t95
        - (theta1_dot * (t99 + (t93 + (t90 + (theta1_dot * t98 + t100)))))
        - (theta0_dot
            * (theta1_dot * t102
                + (t99
                    + (t93
                        + (t90
                            + (t100
                                - (theta0_dot * (s1 * 10.178770321742652 - t98))))))));
    h0v[7] = theta0_dot
        * (theta1_dot * t105 + (t99 + (t93 + (t90 + t94)))
            - (theta0_dot * (s1 * 5.79783077760141 - t103)))
        + (theta1_dot * (t99 + (t93 + (t90 + (t94 + (theta1_dot * t103)))))
            + (t91 + t95));
    h0v[8] = theta0_dot
        * (theta1_dot * t8
            + (t5 + (theta0_dot * (t3 + (t6 * 1.7286073270216438)) - (theta2_dot * t7))))
        + (theta1_dot * (theta1_dot * t3 - (q21 * theta2_dot * 4.8) + t5)
            - (theta2_dot * theta2_dot * t2));
    h0v[9] = theta0_dot
        * (theta1_dot * t115
            + (t113
                + (t114 + (theta0_dot * (t111 + (t69 * 0.9395901072475509)) - t109))))
        + (theta1_dot * (t113 + (theta1_dot * t111 - t109 + t114))
            + (theta2_dot * (theta2_dot * t108 - t109) - (t106 * t107)));
    h0v[10] = theta0_dot
        * (theta1_dot * t122
            + (t120 + (t121 + (theta0_dot * (t119 + (t69 * 0.5207230741328629))))))
        + (theta1_dot * (t120 + (theta1_dot * t119 + t121))
            + (theta2_dot * (theta2_dot * t117 - t118) - (t106 * t116)));
    h0v[11] = theta0_dot
        * (theta1_dot * t129
            + (t127 + (t128 + (theta0_dot * (t126 + (t69 * 0.3053103562393271))))))
        + (theta1_dot * (t127 + (theta1_dot * t126 + t128))
            + (theta2_dot * (theta2_dot * t124 - t125) - (t106 * t123)));
    chv[0] = (-(theta3_dot * (theta3_dot * t134 + t135)))
        - (theta2_dot * (theta2_dot * t139 + (t135 + t138)))
        - (theta1_dot * (theta1_dot * t142 + t143))
        - (theta0_dot
            * (theta0_dot * (t142 + (c0 * 0.8))
                + (t143 + (theta1_dot * (t140 + (t10 * 3.0) - (4.0 * t141))))));
    chv[1] = (-(theta3_dot * (theta3_dot * t145 + t146)))
        - (theta2_dot * (theta2_dot * t149 + (t146 + t148)))
        - (theta1_dot * (theta1_dot * t152 + t153))
        - (theta0_dot
            * (theta0_dot * (t152 + (s0 * 0.8))
                + (t153 + (theta1_dot * (t150 + (t9 * 3.0) + (4.0 * t151))))));
    chv[2] = theta0_dot * t170
        - (theta1_dot
            * (theta0_dot * (s1 * 2.4000000000000004 + t177 + t178 + (3.2 * t171) + t179)
                + (theta1_dot * t176 - t170)))
        - (theta3_dot
            * (theta0_dot * t192
                + (theta1_dot * t192 + (theta3_dot * t185 - t159 - t160 - t161))))
        - (theta2_dot
            * (theta0_dot * t198
                + (theta1_dot * t198
                    + (theta2_dot * t195 + (theta3_dot * t192 - t159 - t160 - t161)))));
    chv[3] = theta1_dot * t205 + (theta0_dot * (t205 + (theta0_dot * t176)))
        - (theta2_dot
            * (theta0_dot * t207 + (t208 + (theta2_dot * t206 - t200 - t202 - t203))))
        - (theta3_dot
            * (theta0_dot * t210
                + (t211
                    + (theta2_dot * t210 + (theta3_dot * t209 - t200 - t202 - t203)))));
    chv[4] = theta0_dot * (t221 + (t208 + (t214 + (theta0_dot * t195)) - t218 - t220))
        + (theta1_dot * (t221 + (t214 + (theta1_dot * t206) - t218 - t220))
            + (theta2_dot * t214 - (theta3_dot * (t217 + (theta3_dot * t215 - t214)))));
    chv[5] = theta0_dot * (t225 + (t222 + (t217 + (t211 + (theta0_dot * t185))) - t224))
        + (theta1_dot * (t225 + (t222 + (t217 + (theta1_dot * t209)) - t224))
            + (theta2_dot * (theta2_dot * t215 + t222) + (theta3_dot * t222)));
    chv[6] = t232;
    chv[7] = -t232;
    chv[8] = 0.0;
    chv[9] = t242;
    chv[10] = 4.0 * t233 - t236 - t240 - t241;
    chv[11] = t242;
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
    let t1 = t0 * -12.723462902178316;
    let t2 = t0 * 7.247288472001763;
    let t3 = s0 * c1 + (c0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t4 = t0 * c2 - (t3 * s2);
    let t5 = t4 * -2.1607591587770547;
    let t6 = t3 * c2 + (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t7 = t4 * c3 - (t6 * s3);
    let t8 = t7 * -1.1744876340594386;
    let t9 = t7 * -0.6509038426660786;
    let t10 = t7 * -0.38163794529915884;
    let t11 = -12.723462902178316 * t3;
    let t12 = 7.247288472001763 * t3;
    let t13 = -2.1607591587770547 * t6;
    let t14 = t6 * c3 + (t4 * s3);
    let t15 = -1.1744876340594386 * t14;
    let t16 = -0.6509038426660786 * t14;
    let t17 = -0.38163794529915884 * t14;
    let t18 = s1 * -10.178770321742654;
    let t19 = s1 * 5.797830777601411;
    let t20 = s1 * c2 + (c1 * s2);
    let t21 = t20 * -1.7286073270216438;
    let t22 = c1 * c2 - (s1 * s2);
    let t23 = c3 * t20 + (s3 * t22);
    let t24 = t23 * -0.9395901072475509;
    let t25 = t23 * -0.5207230741328629;
    let t26 = t23 * -0.3053103562393271;
    let t27 = s2 * -4.321518317554109;
    let t28 = s2 * c3 + (c2 * s3);
    let t29 = t28 * -2.348975268118877;
    let t30 = t28 * -1.3018076853321572;
    let t31 = t28 * -0.7632758905983177;
    let t32 = s2 * 4.321518317554109;
    let t33 = t28 * 2.348975268118877;
    let t34 = t28 * 1.3018076853321572;
    let t35 = t28 * 0.7632758905983177;
    let t36 = s3 * -1.4093851608713261;
    let t37 = s3 * -0.7810846111992943;
    let t38 = s3 * -0.45796553435899057;
    let t39 = t0 * -12.723462902178314;
    let t40 = t3 * -12.723462902178314;
    let q21 = zeta[8];
    let t41 = q21 * 4.8;
    let q31 = zeta[9];
    let t42 = q31 * 3.0;
    let q32 = zeta[10];
    let t43 = 3.0 * q32;
    let q33 = zeta[11];
    let t44 = 3.0 * q33;
    let t45 = t0 * -2.0;
    let t46 = t0 * 2.0;
    let t47 = t7 * -2.0;
    let t48 = t7 * 2.0;
    let t49 = t3 * -2.0;
    let t50 = t3 * 2.0;
    let t51 = t14 * -2.0;
    let t52 = t14 * 2.0;
    let t53 = s1 * -1.6;
    let t54 = s1 * 1.6;
    let t55 = t23 * -1.6;
    let t56 = t23 * 1.6;
    let t57 = t28 * -4.0;
    let t58 = t28 * 4.0;
    let t59 = s3 * -2.4;
    let t60 = s3 * 2.4;
    let t61 = q33 + (q31 - q32);
    let t62 = t61 * 8.0;
    let t63 = q31 * 1.1744876340594386 + (q32 * 0.6509038426660786)
        + (q33 * 0.38163794529915884);
    let t64 = t14 * t63 - (t7 * 0.75);
    let t65 = t14 * -0.75 - (t7 * t63);
    let t66 = c3 * t22 - (s3 * t20);
    let t67 = t66
        * (q31 * 0.9395901072475509 + (q32 * 0.5207230741328629)
            + (q33 * 0.3053103562393271));
    let t68 = t23 * -0.6000000000000001 - t67;
    let t69 = c2 * c3 - (s2 * s3);
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t70 = t69
        * (q12 * 1.5 - (q11 * 1.5) + (q31 * 1.7617314510891577)
            + (q32 * 0.9763557639991178) + (q33 * 0.5724569179487382));
    let t71 = 2.348975268118877 * q31 + (1.3018076853321572 * q32)
        + (0.7632758905983177 * q33);
    let t72 = t28 * (1.125 + (q11 * t71 - (q12 * t71)));
    let t73 = (-t70) - t72;
    let t74 = q11 - q12;
    let t75 = c2 * t74;
    let t76 = 4.321518317554109 * t75 - (s2 * 3.2411387381655823);
    let t77 = t69 * t74;
    let t78 = 2.348975268118877 * t77 - (t28 * 1.7617314510891577);
    let t79 = 1.3018076853321572 * t77 - (t28 * 0.9763557639991178);
    let t80 = 0.7632758905983177 * t77 - (t28 * 0.5724569179487382);
    let t81 = t28 * -1.5 - (t69 * t71);
    let t82 = -t81;
    let t83 = c3
        * (q31 * 2.8187703217426523 + (q32 * 1.5621692223985886)
            + (q33 * 0.9159310687179811));
    let t84 = s3 * -1.7999999999999998 - t83;
    let t85 = c3
        * (q31 * 1.4093851608713261 + (q32 * 0.7810846111992943)
            + (q33 * 0.45796553435899057));
    let t86 = s3 * -0.8999999999999999 - t85;
    let t87 = s3 * 2.8187703217426523;
    let t88 = t42 - t87;
    let t89 = s3 * 1.4093851608713261;
    let t90 = t42 - t89;
    let t91 = s3 * 1.5621692223985886;
    let t92 = t43 - t91;
    let t93 = s3 * 0.7810846111992943;
    let t94 = t43 - t93;
    let t95 = s3 * 0.9159310687179811;
    let t96 = t44 - t95;
    let t97 = s3 * 0.45796553435899057;
    let t98 = t44 - t97;
    let t99 = t52 * t61 - t7;
    let t100 = (-t14) - (t48 * t61);
    let t101 = t61 * t66;
    let t102 = 1.6 * t101;
    let t103 = t23 * -0.8 - t102;
    let t104 = t69 * (t44 + (t42 + (2.0 * q12 - (2.0 * q11)) - t43));
    let t105 = t28 * (1.5 + (4.0 * (t61 * q11) - (4.0 * (t61 * q12))));
    let t106 = (-t104) - t105;
    let t107 = 4.0 * t77;
    let t108 = t28 * 3.0;
    let t109 = t107 - t108;
    let t110 = -t109;
    let t111 = t28 * -2.0 - (4.0 * (t61 * t69));
    let t112 = -t111;
    let t113 = c3 * t61;
    let t114 = 4.8 * t113;
    let t115 = t59 - t114;
    let t116 = 2.4 * t113;
    let t117 = s3 * -1.2 - t116;
    let t118 = t20 * 1.7286073270216438;
    let t119 = t76 - t118;
    let t120 = t23 * 0.9395901072475509;
    let t121 = t78 - t120;
    let t122 = t23 * 0.5207230741328629;
    let t123 = t79 - t122;
    let t124 = t23 * 0.3053103562393271;
    let t125 = t80 - t124;
    let t126 = t78 - t89;
    let t127 = t79 - t93;
    let t128 = t80 - t97;
    let t129 = t41 - (s2 * 6.482277476331165) + (t75 * 8.643036635108219);
    let t130 = t41 + t76;
    let t131 = t99 - (t4 * 1.2);
    let t132 = t100 - (t6 * 1.2);
    let t133 = t20 * 0.96;
    let t134 = t103 - t133;
    let t135 = t111 - (s2 * 2.4);
    let t136 = -t135;
    let t137 = t109 - t56;
    let t138 = -t137;
    let t139 = t109 - t60;
    let t140 = -t139;
    let t141 = t64 - (t4 * 4.08) + (t6 * q21 * 2.1607591587770547);
    let t142 = t65 - (t6 * 4.08) - (2.1607591587770547 * (t4 * q21));
    let t143 = t22 * q21;
    let t144 = t68 - (t20 * 3.264) - (1.7286073270216438 * t143);
    let t145 = t68 - t70 - t72;
    let t146 = c2 * q21;
    let t147 = t81 - (s2 * 8.16) - (4.321518317554109 * t146);
    let t148 = -t147;
    let t149 = q21 * t74;
    let t150 = s2 * (12.239999999999998 + (8.643036635108219 * t149));
    let t151 = c2 * (q12 * 16.32 - (q11 * 16.32) + (q21 * 6.482277476331165));
    let t152 = t69
        * (3.0 * q12 - (3.0 * q11) + (q31 * 3.5234629021783155)
            + (q32 * 1.9527115279982357) + (q33 * 1.1449138358974764));
    let t153 = q31 * 4.697950536237754 + (q32 * 2.6036153706643144)
        + (q33 * 1.5265517811966354);
    let t154 = t28 * (2.25 + (q11 * t153 - (q12 * t153)));
    let t155 = (-t150) - t151 - t152 - t154;
    let t156 = s2 * (6.119999999999999 + (4.321518317554109 * t149));
    let t157 = c2 * (q12 * 8.16 - (q11 * 8.16) + (q21 * 3.2411387381655823));
    let t158 = t73 - t156 - t157;
    let t159 = t121 - t89;
    let t160 = t123 - t93;
    let t161 = t125 - t97;
    let t162 = t84 - t152 - t154;
    let t163 = s3 * 1.7999999999999998;
    let t164 = t73 - t163 - t83;
    let t165 = s3 * 0.8999999999999999;
    let t166 = t73 - t165 - t85;
    let t167 = t129 - t118;
    let t168 = t41 + t119;
    let t169 = t88 - (t28 * 3.5234629021783155) + (t77 * 4.697950536237754);
    let t170 = t42 + t78 - t87;
    let t171 = t42 + t126;
    let t172 = t92 - (t28 * 1.9527115279982357) + (t77 * 2.6036153706643144);
    let t173 = t43 + t79 - t91;
    let t174 = t43 + t127;
    let t175 = t96 - (t28 * 1.1449138358974764) + (t77 * 1.5265517811966354);
    let t176 = t44 + t80 - t95;
    let t177 = t44 + t128;
    let t178 = t103 - t104 - t105;
    let t179 = t69 * (4.0 * q12 - (4.0 * q11) + (q31 * 6.0) - (q32 * 6.0) + (q33 * 6.0));
    let t180 = t28 * (3.0 + (t62 * q11 - (t62 * q12)));
    let t181 = 4.8 * t75 - (s2 * 3.5999999999999996) - t179 - t180;
    let t182 = s2 * 1.7999999999999998;
    let t183 = 2.4 * t75;
    let t184 = t106 - t182 + t183;
    let t185 = t137 - t60;
    let t186 = -t185;
    let t187 = t115 - t179 - t180;
    let t188 = t106 - t60 - t114;
    let t189 = s3 * 1.2;
    let t190 = t106 - t189 - t116;
    let t191 = q31 * 8.0 - (q32 * 8.0) + (q33 * 8.0);
    let t192 = t191 - (s3 * 4.8);
    let t193 = t191 - t60;
    let t194 = -t193;
    let t195 = t169 - t120;
    let t196 = t170 - t120;
    let t197 = t42 + t159;
    let t198 = t172 - t122;
    let t199 = t173 - t122;
    let t200 = t43 + t160;
    let t201 = t175 - t124;
    let t202 = t176 - t124;
    let t203 = t44 + t161;
    let t204 = t131 - (t0 * 1.5) + (t50 * t74);
    let t205 = t132 - (t3 * 1.5) - (t46 * t74);
    let t206 = c1 * t74;
    let t207 = t20 * 1.92;
    let t208 = t101 * 3.2;
    let t209 = t134 - (s1 * 1.2000000000000002) - (1.6 * t206);
    let t210 = t58 + (8.0 * q11 - (8.0 * q12) + (s2 * 4.8)) + (t62 * t69);
    let t211 = q11 * 12.723462902178314 - (7.247288472001763 * q12);
    let t212 = t3 * t211 + (t141 - (t0 * 10.274999999999999));
    let t213 = t142 - (t3 * 10.274999999999999) - (t0 * t211);
    let t214 = t66
        * (q31 * 1.8791802144951018 + (q32 * 1.0414461482657258)
            + (q33 * 0.6106207124786542));
    let t215 = t20 * 6.528;
    let t216 = t23 * 1.2000000000000002;
    let t217 = t143 * 3.4572146540432875;
    let t218 = t144 - (s1 * 8.22)
        - (c1 * (q11 * 10.178770321742652 - (q12 * 5.79783077760141)));
    let t219 = t162 - (t23 * 0.6000000000000001) - t67;
    let t220 = t145 - t163 - t83;
    let t221 = t145 - t165 - t85;
    let t222 = t69 * t153;
    let t223 = s2 * 16.32;
    let t224 = 8.643036635108219 * t146;
    let t225 = t222 + (t108 + (q11 * 45.8 - (q12 * 36.8) + t223) + t224);
    let t226 = q12 * 45.8 - (q11 * 36.8) - t223 - t108 - t224 - t222;
    let t227 = t204 - (c0 * 0.8);
    let t228 = t205 - (s0 * 0.8);
    let t229 = t23 * 0.8;
    let t230 = t187 - t229 - t102;
    let t231 = t178 - t60 - t114;
    let t232 = t178 - t189 - t116;
    let t233 = t210 - (s1 * 3.2);
    let t234 = t210 - t54;
    let t235 = -t234;
    let t236 = t192 - (t28 * 6.0) + (8.0 * t77);
    let t237 = t107 + (t192 - t108);
    let t238 = t107 + (t193 - t108);
    let t239 = -t237;
    let t240 = -t238;
    let t241 = t212 - (c0 * 8.879999999999999);
    let t242 = t213 - (s0 * 8.879999999999999);
    let t243 = t225 - (s1 * 10.178770321742652);
    let t244 = t226 + (s1 * 5.79783077760141);
    let t245 = t181 - t133 - t229 - t102;
    let t246 = t183 + (t178 - t133 - t182);
    let t247 = t236 - (t23 * 3.2);
    let t248 = t236 - t56;
    let t249 = t237 - t56;
    let t250 = t238 - t56;
    let t251 = -t248;
    let t252 = -t249;
    let t253 = -t250;
    let t254 = t144 - t150 - t151 - t152 - t154;
    let t255 = t144 - t156 - t157 - t70 - t72;
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[2][0][2] = t241;
    dm0[2][0][3] = t212;
    dm0[2][0][4] = t141;
    dm0[2][0][5] = t64;
    dm0[2][0][6] = t1;
    dm0[2][0][7] = t2;
    dm0[2][0][8] = t5;
    dm0[2][0][9] = t8;
    dm0[2][0][10] = t9;
    dm0[2][0][11] = t10;
    dm0[2][1][2] = t242;
    dm0[2][1][3] = t213;
    dm0[2][1][4] = t142;
    dm0[2][1][5] = t65;
    dm0[2][1][6] = t11;
    dm0[2][1][7] = t12;
    dm0[2][1][8] = t13;
    dm0[2][1][9] = t15;
    dm0[2][1][10] = t16;
    dm0[2][1][11] = t17;
    dm0[2][2][0] = t241;
    dm0[2][2][1] = t242;
    dm0[2][3][0] = t212;
    dm0[2][3][1] = t213;
    dm0[2][4][0] = t141;
    dm0[2][4][1] = t142;
    dm0[2][5][0] = t64;
    dm0[2][5][1] = t65;
    dm0[2][6][0] = t1;
    dm0[2][6][1] = t11;
    dm0[2][7][0] = t2;
    dm0[2][7][1] = t12;
    dm0[2][8][0] = t5;
    dm0[2][8][1] = t13;
    dm0[2][9][0] = t8;
    dm0[2][9][1] = t15;
    dm0[2][10][0] = t9;
    dm0[2][10][1] = t16;
    dm0[2][11][0] = t10;
    dm0[2][11][1] = t17;
    dm0[3][0][2] = t212;
    dm0[3][0][3] = t212;
    dm0[3][0][4] = t141;
    dm0[3][0][5] = t64;
    dm0[3][0][6] = t1;
    dm0[3][0][7] = t2;
    dm0[3][0][8] = t5;
    dm0[3][0][9] = t8;
    dm0[3][0][10] = t9;
    dm0[3][0][11] = t10;
    dm0[3][1][2] = t213;
    dm0[3][1][3] = t213;
    dm0[3][1][4] = t142;
    dm0[3][1][5] = t65;
    dm0[3][1][6] = t11;
    dm0[3][1][7] = t12;
    dm0[3][1][8] = t13;
    dm0[3][1][9] = t15;
    dm0[3][1][10] = t16;
    dm0[3][1][11] = t17;
    dm0[3][2][0] = t212;
    dm0[3][2][1] = t213;
    dm0[3][2][2] = s1 * -16.44 - t215 - t216 - t217
        - (c1 * (q11 * 20.357540643485304 - (q12 * 11.59566155520282))) - t214;
    dm0[3][2][3] = t218;
    dm0[3][2][4] = t144;
    dm0[3][2][5] = t68;
    dm0[3][2][6] = t18;
    dm0[3][2][7] = t19;
    dm0[3][2][8] = t21;
    dm0[3][2][9] = t24;
    dm0[3][2][10] = t25;
    dm0[3][2][11] = t26;
    dm0[3][3][0] = t212;
    dm0[3][3][1] = t213;
    dm0[3][3][2] = t218;
    dm0[3][4][0] = t141;
    dm0[3][4][1] = t142;
    dm0[3][4][2] = t144;
    dm0[3][5][0] = t64;
    dm0[3][5][1] = t65;
    dm0[3][5][2] = t68;
    dm0[3][6][0] = t1;
    dm0[3][6][1] = t11;
    dm0[3][6][2] = t18;
    dm0[3][7][0] = t2;
    dm0[3][7][1] = t12;
    dm0[3][7][2] = t19;
    dm0[3][8][0] = t5;
    dm0[3][8][1] = t13;
    dm0[3][8][2] = t21;
    dm0[3][9][0] = t8;
    dm0[3][9][1] = t15;
    dm0[3][9][2] = t24;
    dm0[3][10][0] = t9;
    dm0[3][10][1] = t16;
    dm0[3][10][2] = t25;
    dm0[3][11][0] = t10;
    dm0[3][11][1] = t17;
    dm0[3][11][2] = t26;
    dm0[4][0][2] = t141;
    dm0[4][0][3] = t141;
    dm0[4][0][4] = t141;
    dm0[4][0][5] = t64;
    dm0[4][0][8] = t5;
    dm0[4][0][9] = t8;
    dm0[4][0][10] = t9;
    dm0[4][0][11] = t10;
    dm0[4][1][2] = t142;
    dm0[4][1][3] = t142;
    dm0[4][1][4] = t142;
    dm0[4][1][5] = t65;
    dm0[4][1][8] = t13;
    dm0[4][1][9] = t15;
    dm0[4][1][10] = t16;
    dm0[4][1][11] = t17;
    dm0[4][2][0] = t141;
    dm0[4][2][1] = t142;
    dm0[4][2][2] = t155 - t215 - t216 - t217 - t214;
    dm0[4][2][3] = t254;
    dm0[4][2][4] = t255;
    dm0[4][2][5] = t145;
    dm0[4][2][6] = t147;
    dm0[4][2][7] = t148;
    dm0[4][2][8] = t119;
    dm0[4][2][9] = t121;
    dm0[4][2][10] = t123;
    dm0[4][2][11] = t125;
    dm0[4][3][0] = t141;
    dm0[4][3][1] = t142;
    dm0[4][3][2] = t254;
    dm0[4][3][3] = t155;
    dm0[4][3][4] = t158;
    dm0[4][3][5] = t73;
    dm0[4][3][6] = t147;
    dm0[4][3][7] = t148;
    dm0[4][3][8] = t76;
    dm0[4][3][9] = t78;
    dm0[4][3][10] = t79;
    dm0[4][3][11] = t80;
    dm0[4][4][0] = t141;
    dm0[4][4][1] = t142;
    dm0[4][4][2] = t255;
    dm0[4][4][3] = t158;
    dm0[4][4][6] = t147;
    dm0[4][4][7] = t148;
    dm0[4][5][0] = t64;
    dm0[4][5][1] = t65;
    dm0[4][5][2] = t145;
    dm0[4][5][3] = t73;
    dm0[4][5][6] = t81;
    dm0[4][5][7] = t82;
    dm0[4][6][2] = t147;
    dm0[4][6][3] = t147;
    dm0[4][6][4] = t147;
    dm0[4][6][5] = t81;
    dm0[4][6][8] = t27;
    dm0[4][6][9] = t29;
    dm0[4][6][10] = t30;
    dm0[4][6][11] = t31;
    dm0[4][7][2] = t148;
    dm0[4][7][3] = t148;
    dm0[4][7][4] = t148;
    dm0[4][7][5] = t82;
    dm0[4][7][8] = t32;
    dm0[4][7][9] = t33;
    dm0[4][7][10] = t34;
    dm0[4][7][11] = t35;
    dm0[4][8][0] = t5;
    dm0[4][8][1] = t13;
    dm0[4][8][2] = t119;
    dm0[4][8][3] = t76;
    dm0[4][8][6] = t27;
    dm0[4][8][7] = t32;
    dm0[4][9][0] = t8;
    dm0[4][9][1] = t15;
    dm0[4][9][2] = t121;
    dm0[4][9][3] = t78;
    dm0[4][9][6] = t29;
    dm0[4][9][7] = t33;
    dm0[4][10][0] = t9;
    dm0[4][10][1] = t16;
    dm0[4][10][2] = t123;
    dm0[4][10][3] = t79;
    dm0[4][10][6] = t30;
    dm0[4][10][7] = t34;
    dm0[4][11][0] = t10;
    dm0[4][11][1] = t17;
    dm0[4][11][2] = t125;
    dm0[4][11][3] = t80;
    dm0[4][11][6] = t31;
    dm0[4][11][7] = t35;
    dm0[5][0][2] = t64;
    dm0[5][0][3] = t64;
    dm0[5][0][4] = t64;
    dm0[5][0][5] = t64;
    dm0[5][0][9] = t8;
    dm0[5][0][10] = t9;
    dm0[5][0][11] = t10;
    dm0[5][1][2] = t65;
    dm0[5][1][3] = t65;
    dm0[5][1][4] = t65;
    dm0[5][1][5] = t65;
    dm0[5][1][9] = t15;
    dm0[5][1][10] = t16;
    dm0[5][1][11] = t17;
    dm0[5][2][0] = t64;
    dm0[5][2][1] = t65;
    dm0[5][2][2] = t162 - t216 - t214;
    dm0[5][2][3] = t219;
    dm0[5][2][4] = t220;
    dm0[5][2][5] = t221;
    dm0[5][2][6] = t81;
    dm0[5][2][7] = t82;
    dm0[5][2][9] = t159;
    dm0[5][2][10] = t160;
    dm0[5][2][11] = t161;
    dm0[5][3][0] = t64;
    dm0[5][3][1] = t65;
    dm0[5][3][2] = t219;
    dm0[5][3][3] = t162;
    dm0[5][3][4] = t164;
    dm0[5][3][5] = t166;
    dm0[5][3][6] = t81;
    dm0[5][3][7] = t82;
    dm0[5][3][9] = t126;
    dm0[5][3][10] = t127;
    dm0[5][3][11] = t128;
    dm0[5][4][0] = t64;
    dm0[5][4][1] = t65;
    dm0[5][4][2] = t220;
    dm0[5][4][3] = t164;
    dm0[5][4][4] = t84;
    dm0[5][4][5] = t86;
    dm0[5][4][6] = t81;
    dm0[5][4][7] = t82;
    dm0[5][4][9] = t36;
    dm0[5][4][10] = t37;
    dm0[5][4][11] = t38;
    dm0[5][5][0] = t64;
    dm0[5][5][1] = t65;
    dm0[5][5][2] = t221;
    dm0[5][5][3] = t166;
    dm0[5][5][4] = t86;
    dm0[5][5][6] = t81;
    dm0[5][5][7] = t82;
    dm0[5][6][2] = t81;
    dm0[5][6][3] = t81;
    dm0[5][6][4] = t81;
    dm0[5][6][5] = t81;
    dm0[5][6][9] = t29;
    dm0[5][6][10] = t30;
    dm0[5][6][11] = t31;
    dm0[5][7][2] = t82;
    dm0[5][7][3] = t82;
    dm0[5][7][4] = t82;
    dm0[5][7][5] = t82;
    dm0[5][7][9] = t33;
    dm0[5][7][10] = t34;
    dm0[5][7][11] = t35;
    dm0[5][9][0] = t8;
    dm0[5][9][1] = t15;
    dm0[5][9][2] = t159;
    dm0[5][9][3] = t126;
    dm0[5][9][4] = t36;
    dm0[5][9][6] = t29;
    dm0[5][9][7] = t33;
    dm0[5][10][0] = t9;
    dm0[5][10][1] = t16;
    dm0[5][10][2] = t160;
    dm0[5][10][3] = t127;
    dm0[5][10][4] = t37;
    dm0[5][10][6] = t30;
    dm0[5][10][7] = t34;
    dm0[5][11][0] = t10;
    dm0[5][11][1] = t17;
    dm0[5][11][2] = t161;
    dm0[5][11][3] = t128;
    dm0[5][11][4] = t38;
    dm0[5][11][6] = t31;
    dm0[5][11][7] = t35;
    dm0[6][0][2] = t39;
    dm0[6][0][3] = t39;
    dm0[6][1][2] = t40;
    dm0[6][1][3] = t40;
    dm0[6][2][0] = t39;
    dm0[6][2][1] = t40;
    dm0[6][2][2] = t225 - (s1 * 20.357540643485304);
    dm0[6][2][3] = t243;
    dm0[6][2][4] = t148;
    dm0[6][2][5] = t82;
    dm0[6][2][8] = t32;
    dm0[6][2][9] = t33;
    dm0[6][2][10] = t34;
    dm0[6][2][11] = t35;
    dm0[6][3][0] = t39;
    dm0[6][3][1] = t40;
    dm0[6][3][2] = t243;
    dm0[6][3][3] = t225;
    dm0[6][3][4] = t148;
    dm0[6][3][5] = t82;
    dm0[6][3][8] = t32;
    dm0[6][3][9] = t33;
    dm0[6][3][10] = t34;
    dm0[6][3][11] = t35;
    dm0[6][4][2] = t148;
    dm0[6][4][3] = t148;
    dm0[6][5][2] = t82;
    dm0[6][5][3] = t82;
    dm0[6][8][2] = t32;
    dm0[6][8][3] = t32;
    dm0[6][9][2] = t33;
    dm0[6][9][3] = t33;
    dm0[6][10][2] = t34;
    dm0[6][10][3] = t34;
    dm0[6][11][2] = t35;
    dm0[6][11][3] = t35;
    dm0[7][0][2] = t2;
    dm0[7][0][3] = t2;
    dm0[7][1][2] = t12;
    dm0[7][1][3] = t12;
    dm0[7][2][0] = t2;
    dm0[7][2][1] = t12;
    dm0[7][2][2] = t226 + (s1 * 11.59566155520282);
    dm0[7][2][3] = t244;
    dm0[7][2][4] = t147;
    dm0[7][2][5] = t81;
    dm0[7][2][8] = t27;
    dm0[7][2][9] = t29;
    dm0[7][2][10] = t30;
    dm0[7][2][11] = t31;
    dm0[7][3][0] = t2;
    dm0[7][3][1] = t12;
    dm0[7][3][2] = t244;
    dm0[7][3][3] = t226;
    dm0[7][3][4] = t147;
    dm0[7][3][5] = t81;
    dm0[7][3][8] = t27;
    dm0[7][3][9] = t29;
    dm0[7][3][10] = t30;
    dm0[7][3][11] = t31;
    dm0[7][4][2] = t147;
    dm0[7][4][3] = t147;
    dm0[7][5][2] = t81;
    dm0[7][5][3] = t81;
    dm0[7][8][2] = t27;
    dm0[7][8][3] = t27;
    dm0[7][9][2] = t29;
    dm0[7][9][3] = t29;
    dm0[7][10][2] = t30;
    dm0[7][10][3] = t30;
    dm0[7][11][2] = t31;
    dm0[7][11][3] = t31;
    dm0[8][0][2] = t5;
    dm0[8][0][3] = t5;
    dm0[8][0][4] = t5;
    dm0[8][1][2] = t13;
    dm0[8][1][3] = t13;
    dm0[8][1][4] = t13;
    dm0[8][2][0] = t5;
    dm0[8][2][1] = t13;
    dm0[8][2][2] = t129 - (t20 * 3.4572146540432875);
    dm0[8][2][3] = t167;
    dm0[8][2][4] = t168;
    dm0[8][2][6] = t27;
    dm0[8][2][7] = t32;
    dm0[8][3][0] = t5;
    dm0[8][3][1] = t13;
    dm0[8][3][2] = t167;
    dm0[8][3][3] = t129;
    dm0[8][3][4] = t130;
    dm0[8][3][6] = t27;
    dm0[8][3][7] = t32;
    dm0[8][4][0] = t5;
    dm0[8][4][1] = t13;
    dm0[8][4][2] = t168;
    dm0[8][4][3] = t130;
    dm0[8][4][4] = t41;
    dm0[8][4][6] = t27;
    dm0[8][4][7] = t32;
    dm0[8][6][2] = t27;
    dm0[8][6][3] = t27;
    dm0[8][6][4] = t27;
    dm0[8][7][2] = t32;
    dm0[8][7][3] = t32;
    dm0[8][7][4] = t32;
    dm0[9][0][2] = t8;
    dm0[9][0][3] = t8;
    dm0[9][0][4] = t8;
    dm0[9][0][5] = t8;
    dm0[9][1][2] = t15;
    dm0[9][1][3] = t15;
    dm0[9][1][4] = t15;
    dm0[9][1][5] = t15;
    dm0[9][2][0] = t8;
    dm0[9][2][1] = t15;
    dm0[9][2][2] = t169 - (t23 * 1.8791802144951018);
    dm0[9][2][3] = t195;
    dm0[9][2][4] = t196;
    dm0[9][2][5] = t197;
    dm0[9][2][6] = t29;
    dm0[9][2][7] = t33;
    dm0[9][3][0] = t8;
    dm0[9][3][1] = t15;
    dm0[9][3][2] = t195;
    dm0[9][3][3] = t169;
    dm0[9][3][4] = t170;
    dm0[9][3][5] = t171;
    dm0[9][3][6] = t29;
    dm0[9][3][7] = t33;
    dm0[9][4][0] = t8;
    dm0[9][4][1] = t15;
    dm0[9][4][2] = t196;
    dm0[9][4][3] = t170;
    dm0[9][4][4] = t88;
    dm0[9][4][5] = t90;
    dm0[9][4][6] = t29;
    dm0[9][4][7] = t33;
    dm0[9][5][0] = t8;
    dm0[9][5][1] = t15;
    dm0[9][5][2] = t197;
    dm0[9][5][3] = t171;
    dm0[9][5][4] = t90;
    dm0[9][5][5] = t42;
    dm0[9][5][6] = t29;
    dm0[9][5][7] = t33;
    dm0[9][6][2] = t29;
    dm0[9][6][3] = t29;
    dm0[9][6][4] = t29;
    dm0[9][6][5] = t29;
    dm0[9][7][2] = t33;
    dm0[9][7][3] = t33;
    dm0[9][7][4] = t33;
    dm0[9][7][5] = t33;
    dm0[10][0][2] = t9;
    dm0[10][0][3] = t9;
    dm0[10][0][4] = t9;
    dm0[10][0][5] = t9;
    dm0[10][1][2] = t16;
    dm0[10][1][3] = t16;
    dm0[10][1][4] = t16;
    dm0[10][1][5] = t16;
    dm0[10][2][0] = t9;
    dm0[10][2][1] = t16;
    dm0[10][2][2] = t172 - (t23 * 1.0414461482657258);
    dm0[10][2][3] = t198;
    dm0[10][2][4] = t199;
    dm0[10][2][5] = t200;
    dm0[10][2][6] = t30;
    dm0[10][2][7] = t34;
    dm0[10][3][0] = t9;
    dm0[10][3][1] = t16;
    dm0[10][3][2] = t198;
    dm0[10][3][3] = t172;
    dm0[10][3][4] = t173;
    dm0[10][3][5] = t174;
    dm0[10][3][6] = t30;
    dm0[10][3][7] = t34;
    dm0[10][4][0] = t9;
    dm0[10][4][1] = t16;
    dm0[10][4][2] = t199;
    dm0[10][4][3] = t173;
    dm0[10][4][4] = t92;
    dm0[10][4][5] = t94;
    dm0[10][4][6] = t30;
    dm0[10][4][7] = t34;
    dm0[10][5][0] = t9;
    dm0[10][5][1] = t16;
    dm0[10][5][2] = t200;
    dm0[10][5][3] = t174;
    dm0[10][5][4] = t94;
    dm0[10][5][5] = t43;
    dm0[10][5][6] = t30;
    dm0[10][5][7] = t34;
    dm0[10][6][2] = t30;
    dm0[10][6][3] = t30;
    dm0[10][6][4] = t30;
    dm0[10][6][5] = t30;
    dm0[10][7][2] = t34;
    dm0[10][7][3] = t34;
    dm0[10][7][4] = t34;
    dm0[10][7][5] = t34;
    dm0[11][0][2] = t10;
    dm0[11][0][3] = t10;
    dm0[11][0][4] = t10;
    dm0[11][0][5] = t10;
    dm0[11][1][2] = t17;
    dm0[11][1][3] = t17;
    dm0[11][1][4] = t17;
    dm0[11][1][5] = t17;
    dm0[11][2][0] = t10;
    dm0[11][2][1] = t17;
    dm0[11][2][2] = t175 - (t23 * 0.6106207124786542);
    dm0[11][2][3] = t201;
    dm0[11][2][4] = t202;
    dm0[11][2][5] = t203;
    dm0[11][2][6] = t31;
    dm0[11][2][7] = t35;
    dm0[11][3][0] = t10;
    dm0[11][3][1] = t17;
    dm0[11][3][2] = t201;
    dm0[11][3][3] = t175;
    dm0[11][3][4] = t176;
    dm0[11][3][5] = t177;
    dm0[11][3][6] = t31;
    dm0[11][3][7] = t35;
    dm0[11][4][0] = t10;
    dm0[11][4][1] = t17;
    dm0[11][4][2] = t202;
    dm0[11][4][3] = t176;
    dm0[11][4][4] = t96;
    dm0[11][4][5] = t98;
    dm0[11][4][6] = t31;
    dm0[11][4][7] = t35;
    dm0[11][5][0] = t10;
    dm0[11][5][1] = t17;
    dm0[11][5][2] = t203;
    dm0[11][5][3] = t177;
    dm0[11][5][4] = t98;
    dm0[11][5][5] = t44;
    dm0[11][5][6] = t31;
    dm0[11][5][7] = t35;
    dm0[11][6][2] = t31;
    dm0[11][6][3] = t31;
    dm0[11][6][4] = t31;
    dm0[11][6][5] = t31;
    dm0[11][7][2] = t35;
    dm0[11][7][3] = t35;
    dm0[11][7][4] = t35;
    dm0[11][7][5] = t35;
    dcm[2][0][2] = t227;
    dcm[2][0][3] = t204;
    dcm[2][0][4] = t131;
    dcm[2][0][5] = t99;
    dcm[2][0][6] = t45;
    dcm[2][0][7] = t46;
    dcm[2][0][9] = t47;
    dcm[2][0][10] = t48;
    dcm[2][0][11] = t47;
    dcm[2][1][2] = t228;
    dcm[2][1][3] = t205;
    dcm[2][1][4] = t132;
    dcm[2][1][5] = t100;
    dcm[2][1][6] = t49;
    dcm[2][1][7] = t50;
    dcm[2][1][9] = t51;
    dcm[2][1][10] = t52;
    dcm[2][1][11] = t51;
    dcm[2][2][0] = t227;
    dcm[2][2][1] = t228;
    dcm[2][3][0] = t204;
    dcm[2][3][1] = t205;
    dcm[2][4][0] = t131;
    dcm[2][4][1] = t132;
    dcm[2][5][0] = t99;
    dcm[2][5][1] = t100;
    dcm[2][6][0] = t45;
    dcm[2][6][1] = t49;
    dcm[2][7][0] = t46;
    dcm[2][7][1] = t50;
    dcm[2][9][0] = t47;
    dcm[2][9][1] = t51;
    dcm[2][10][0] = t48;
    dcm[2][10][1] = t52;
    dcm[2][11][0] = t47;
    dcm[2][11][1] = t51;
    dcm[3][0][2] = t204;
    dcm[3][0][3] = t204;
    dcm[3][0][4] = t131;
    dcm[3][0][5] = t99;
    dcm[3][0][6] = t45;
    dcm[3][0][7] = t46;
    dcm[3][0][9] = t47;
    dcm[3][0][10] = t48;
    dcm[3][0][11] = t47;
    dcm[3][1][2] = t205;
    dcm[3][1][3] = t205;
    dcm[3][1][4] = t132;
    dcm[3][1][5] = t100;
    dcm[3][1][6] = t49;
    dcm[3][1][7] = t50;
    dcm[3][1][9] = t51;
    dcm[3][1][10] = t52;
    dcm[3][1][11] = t51;
    dcm[3][2][0] = t204;
    dcm[3][2][1] = t205;
    dcm[3][2][2] = s1 * -2.4000000000000004 - t207 - t56 - (t206 * 3.2) - t208;
    dcm[3][2][3] = t209;
    dcm[3][2][4] = t134;
    dcm[3][2][5] = t103;
    dcm[3][2][6] = t53;
    dcm[3][2][7] = t54;
    dcm[3][2][9] = t55;
    dcm[3][2][10] = t56;
    dcm[3][2][11] = t55;
    dcm[3][3][0] = t204;
    dcm[3][3][1] = t205;
    dcm[3][3][2] = t209;
    dcm[3][4][0] = t131;
    dcm[3][4][1] = t132;
    dcm[3][4][2] = t134;
    dcm[3][5][0] = t99;
    dcm[3][5][1] = t100;
    dcm[3][5][2] = t103;
    dcm[3][6][0] = t45;
    dcm[3][6][1] = t49;
    dcm[3][6][2] = t53;
    dcm[3][7][0] = t46;
    dcm[3][7][1] = t50;
    dcm[3][7][2] = t54;
    dcm[3][9][0] = t47;
    dcm[3][9][1] = t51;
    dcm[3][9][2] = t55;
    dcm[3][10][0] = t48;
    dcm[3][10][1] = t52;
    dcm[3][10][2] = t56;
    dcm[3][11][0] = t47;
    dcm[3][11][1] = t51;
    dcm[3][11][2] = t55;
    dcm[4][0][2] = t131;
    dcm[4][0][3] = t131;
    dcm[4][0][4] = t131;
    dcm[4][0][5] = t99;
    dcm[4][0][9] = t47;
    dcm[4][0][10] = t48;
    dcm[4][0][11] = t47;
    dcm[4][1][2] = t132;
    dcm[4][1][3] = t132;
    dcm[4][1][4] = t132;
    dcm[4][1][5] = t100;
    dcm[4][1][9] = t51;
    dcm[4][1][10] = t52;
    dcm[4][1][11] = t51;
    dcm[4][2][0] = t131;
    dcm[4][2][1] = t132;
    dcm[4][2][2] = t181 - t207 - t56 - t208;
    dcm[4][2][3] = t245;
    dcm[4][2][4] = t246;
    dcm[4][2][5] = t178;
    dcm[4][2][6] = t135;
    dcm[4][2][7] = t136;
    dcm[4][2][9] = t137;
    dcm[4][2][10] = t138;
    dcm[4][2][11] = t137;
    dcm[4][3][0] = t131;
    dcm[4][3][1] = t132;
    dcm[4][3][2] = t245;
    dcm[4][3][3] = t181;
    dcm[4][3][4] = t184;
    dcm[4][3][5] = t106;
    dcm[4][3][6] = t135;
    dcm[4][3][7] = t136;
    dcm[4][3][9] = t109;
    dcm[4][3][10] = t110;
    dcm[4][3][11] = t109;
    dcm[4][4][0] = t131;
    dcm[4][4][1] = t132;
    dcm[4][4][2] = t246;
    dcm[4][4][3] = t184;
    dcm[4][4][6] = t135;
    dcm[4][4][7] = t136;
    dcm[4][5][0] = t99;
    dcm[4][5][1] = t100;
    dcm[4][5][2] = t178;
    dcm[4][5][3] = t106;
    dcm[4][5][6] = t111;
    dcm[4][5][7] = t112;
    dcm[4][6][2] = t135;
    dcm[4][6][3] = t135;
    dcm[4][6][4] = t135;
    dcm[4][6][5] = t111;
    dcm[4][6][9] = t57;
    dcm[4][6][10] = t58;
    dcm[4][6][11] = t57;
    dcm[4][7][2] = t136;
    dcm[4][7][3] = t136;
    dcm[4][7][4] = t136;
    dcm[4][7][5] = t112;
    dcm[4][7][9] = t58;
    dcm[4][7][10] = t57;
    dcm[4][7][11] = t58;
    dcm[4][9][0] = t47;
    dcm[4][9][1] = t51;
    dcm[4][9][2] = t137;
    dcm[4][9][3] = t109;
    dcm[4][9][6] = t57;
    dcm[4][9][7] = t58;
    dcm[4][10][0] = t48;
    dcm[4][10][1] = t52;
    dcm[4][10][2] = t138;
    dcm[4][10][3] = t110;
    dcm[4][10][6] = t58;
    dcm[4][10][7] = t57;
    dcm[4][11][0] = t47;
    dcm[4][11][1] = t51;
    dcm[4][11][2] = t137;
    dcm[4][11][3] = t109;
    dcm[4][11][6] = t57;
    dcm[4][11][7] = t58;
    dcm[5][0][2] = t99;
    dcm[5][0][3] = t99;
    dcm[5][0][4] = t99;
    dcm[5][0][5] = t99;
    dcm[5][0][9] = t47;
    dcm[5][0][10] = t48;
    dcm[5][0][11] = t47;
    dcm[5][1][2] = t100;
    dcm[5][1][3] = t100;
    dcm[5][1][4] = t100;
    dcm[5][1][5] = t100;
    dcm[5][1][9] = t51;
    dcm[5][1][10] = t52;
    dcm[5][1][11] = t51;
    dcm[5][2][0] = t99;
    dcm[5][2][1] = t100;
    dcm[5][2][2] = t187 - t56 - t208;
    dcm[5][2][3] = t230;
    dcm[5][2][4] = t231;
    dcm[5][2][5] = t232;
    dcm[5][2][6] = t111;
    dcm[5][2][7] = t112;
    dcm[5][2][9] = t185;
    dcm[5][2][10] = t186;
    dcm[5][2][11] = t185;
    dcm[5][3][0] = t99;
    dcm[5][3][1] = t100;
    dcm[5][3][2] = t230;
    dcm[5][3][3] = t187;
    dcm[5][3][4] = t188;
    dcm[5][3][5] = t190;
    dcm[5][3][6] = t111;
    dcm[5][3][7] = t112;
    dcm[5][3][9] = t139;
    dcm[5][3][10] = t140;
    dcm[5][3][11] = t139;
    dcm[5][4][0] = t99;
    dcm[5][4][1] = t100;
    dcm[5][4][2] = t231;
    dcm[5][4][3] = t188;
    dcm[5][4][4] = t115;
    dcm[5][4][5] = t117;
    dcm[5][4][6] = t111;
    dcm[5][4][7] = t112;
    dcm[5][4][9] = t59;
    dcm[5][4][10] = t60;
    dcm[5][4][11] = t59;
    dcm[5][5][0] = t99;
    dcm[5][5][1] = t100;
    dcm[5][5][2] = t232;
    dcm[5][5][3] = t190;
    dcm[5][5][4] = t117;
    dcm[5][5][6] = t111;
    dcm[5][5][7] = t112;
    dcm[5][6][2] = t111;
    dcm[5][6][3] = t111;
    dcm[5][6][4] = t111;
    dcm[5][6][5] = t111;
    dcm[5][6][9] = t57;
    dcm[5][6][10] = t58;
    dcm[5][6][11] = t57;
    dcm[5][7][2] = t112;
    dcm[5][7][3] = t112;
    dcm[5][7][4] = t112;
    dcm[5][7][5] = t112;
    dcm[5][7][9] = t58;
    dcm[5][7][10] = t57;
    dcm[5][7][11] = t58;
    dcm[5][9][0] = t47;
    dcm[5][9][1] = t51;
    dcm[5][9][2] = t185;
    dcm[5][9][3] = t139;
    dcm[5][9][4] = t59;
    dcm[5][9][6] = t57;
    dcm[5][9][7] = t58;
    dcm[5][10][0] = t48;
    dcm[5][10][1] = t52;
    dcm[5][10][2] = t186;
    dcm[5][10][3] = t140;
    dcm[5][10][4] = t60;
    dcm[5][10][6] = t58;
    dcm[5][10][7] = t57;
    dcm[5][11][0] = t47;
    dcm[5][11][1] = t51;
    dcm[5][11][2] = t185;
    dcm[5][11][3] = t139;
    dcm[5][11][4] = t59;
    dcm[5][11][6] = t57;
    dcm[5][11][7] = t58;
    dcm[6][0][2] = t45;
    dcm[6][0][3] = t45;
    dcm[6][1][2] = t49;
    dcm[6][1][3] = t49;
    dcm[6][2][0] = t45;
    dcm[6][2][1] = t49;
    dcm[6][2][2] = t233;
    dcm[6][2][3] = t234;
    dcm[6][2][4] = t136;
    dcm[6][2][5] = t112;
    dcm[6][2][9] = t58;
    dcm[6][2][10] = t57;
    dcm[6][2][11] = t58;
    dcm[6][3][0] = t45;
    dcm[6][3][1] = t49;
    dcm[6][3][2] = t234;
    dcm[6][3][3] = t210;
    dcm[6][3][4] = t136;
    dcm[6][3][5] = t112;
    dcm[6][3][9] = t58;
    dcm[6][3][10] = t57;
    dcm[6][3][11] = t58;
    dcm[6][4][2] = t136;
    dcm[6][4][3] = t136;
    dcm[6][5][2] = t112;
    dcm[6][5][3] = t112;
    dcm[6][9][2] = t58;
    dcm[6][9][3] = t58;
    dcm[6][10][2] = t57;
    dcm[6][10][3] = t57;
    dcm[6][11][2] = t58;
    dcm[6][11][3] = t58;
    dcm[7][0][2] = t46;
    dcm[7][0][3] = t46;
    dcm[7][1][2] = t50;
    dcm[7][1][3] = t50;
    dcm[7][2][0] = t46;
    dcm[7][2][1] = t50;
    dcm[7][2][2] = -t233;
    dcm[7][2][3] = t235;
    dcm[7][2][4] = t135;
    dcm[7][2][5] = t111;
    dcm[7][2][9] = t57;
    dcm[7][2][10] = t58;
    dcm[7][2][11] = t57;
    dcm[7][3][0] = t46;
    dcm[7][3][1] = t50;
    dcm[7][3][2] = t235;
    dcm[7][3][3] = -t210;
    dcm[7][3][4] = t135;
    dcm[7][3][5] = t111;
    dcm[7][3][9] = t57;
    dcm[7][3][10] = t58;
    dcm[7][3][11] = t57;
    dcm[7][4][2] = t135;
    dcm[7][4][3] = t135;
    dcm[7][5][2] = t111;
    dcm[7][5][3] = t111;
    dcm[7][9][2] = t57;
    dcm[7][9][3] = t57;
    dcm[7][10][2] = t58;
    dcm[7][10][3] = t58;
    dcm[7][11][2] = t57;
    dcm[7][11][3] = t57;
    dcm[9][0][2] = t47;
    dcm[9][0][3] = t47;
    dcm[9][0][4] = t47;
    dcm[9][0][5] = t47;
    dcm[9][1][2] = t51;
    dcm[9][1][3] = t51;
    dcm[9][1][4] = t51;
    dcm[9][1][5] = t51;
    dcm[9][2][0] = t47;
    dcm[9][2][1] = t51;
    dcm[9][2][2] = t247;
    dcm[9][2][3] = t248;
    dcm[9][2][4] = t249;
    dcm[9][2][5] = t250;
    dcm[9][2][6] = t57;
    dcm[9][2][7] = t58;
    dcm[9][3][0] = t47;
    dcm[9][3][1] = t51;
    dcm[9][3][2] = t248;
    dcm[9][3][3] = t236;
    dcm[9][3][4] = t237;
    dcm[9][3][5] = t238;
    dcm[9][3][6] = t57;
    dcm[9][3][7] = t58;
    dcm[9][4][0] = t47;
    dcm[9][4][1] = t51;
    dcm[9][4][2] = t249;
    dcm[9][4][3] = t237;
    dcm[9][4][4] = t192;
    dcm[9][4][5] = t193;
    dcm[9][4][6] = t57;
    dcm[9][4][7] = t58;
    dcm[9][5][0] = t47;
    dcm[9][5][1] = t51;
    dcm[9][5][2] = t250;
    dcm[9][5][3] = t238;
    dcm[9][5][4] = t193;
    dcm[9][5][5] = t62;
    dcm[9][5][6] = t57;
    dcm[9][5][7] = t58;
    dcm[9][6][2] = t57;
    dcm[9][6][3] = t57;
    dcm[9][6][4] = t57;
    dcm[9][6][5] = t57;
    dcm[9][7][2] = t58;
    dcm[9][7][3] = t58;
    dcm[9][7][4] = t58;
    dcm[9][7][5] = t58;
    dcm[10][0][2] = t48;
    dcm[10][0][3] = t48;
    dcm[10][0][4] = t48;
    dcm[10][0][5] = t48;
    dcm[10][1][2] = t52;
    dcm[10][1][3] = t52;
    dcm[10][1][4] = t52;
    dcm[10][1][5] = t52;
    dcm[10][2][0] = t48;
    dcm[10][2][1] = t52;
    dcm[10][2][2] = -t247;
    dcm[10][2][3] = t251;
    dcm[10][2][4] = t252;
    dcm[10][2][5] = t253;
    dcm[10][2][6] = t58;
    dcm[10][2][7] = t57;
    dcm[10][3][0] = t48;
    dcm[10][3][1] = t52;
    dcm[10][3][2] = t251;
    dcm[10][3][3] = -t236;
    dcm[10][3][4] = t239;
    dcm[10][3][5] = t240;
    dcm[10][3][6] = t58;
    dcm[10][3][7] = t57;
    dcm[10][4][0] = t48;
    dcm[10][4][1] = t52;
    dcm[10][4][2] = t252;
    dcm[10][4][3] = t239;
    dcm[10][4][4] = -t192;
    dcm[10][4][5] = t194;
    dcm[10][4][6] = t58;
    dcm[10][4][7] = t57;
    dcm[10][5][0] = t48;
    dcm[10][5][1] = t52;
    dcm[10][5][2] = t253;
    dcm[10][5][3] = t240;
    dcm[10][5][4] = t194;
    dcm[10][5][5] = 8.0 * (-t61);
    dcm[10][5][6] = t58;
    dcm[10][5][7] = t57;
    dcm[10][6][2] = t58;
    dcm[10][6][3] = t58;
    dcm[10][6][4] = t58;
    dcm[10][6][5] = t58;
    dcm[10][7][2] = t57;
    dcm[10][7][3] = t57;
    dcm[10][7][4] = t57;
    dcm[10][7][5] = t57;
    dcm[11][0][2] = t47;
    dcm[11][0][3] = t47;
    dcm[11][0][4] = t47;
    dcm[11][0][5] = t47;
    dcm[11][1][2] = t51;
    dcm[11][1][3] = t51;
    dcm[11][1][4] = t51;
    dcm[11][1][5] = t51;
    dcm[11][2][0] = t47;
    dcm[11][2][1] = t51;
    dcm[11][2][2] = t247;
    dcm[11][2][3] = t248;
    dcm[11][2][4] = t249;
    dcm[11][2][5] = t250;
    dcm[11][2][6] = t57;
    dcm[11][2][7] = t58;
    dcm[11][3][0] = t47;
    dcm[11][3][1] = t51;
    dcm[11][3][2] = t248;
    dcm[11][3][3] = t236;
    dcm[11][3][4] = t237;
    dcm[11][3][5] = t238;
    dcm[11][3][6] = t57;
    dcm[11][3][7] = t58;
    dcm[11][4][0] = t47;
    dcm[11][4][1] = t51;
    dcm[11][4][2] = t249;
    dcm[11][4][3] = t237;
    dcm[11][4][4] = t192;
    dcm[11][4][5] = t193;
    dcm[11][4][6] = t57;
    dcm[11][4][7] = t58;
    dcm[11][5][0] = t47;
    dcm[11][5][1] = t51;
    dcm[11][5][2] = t250;
    dcm[11][5][3] = t238;
    dcm[11][5][4] = t193;
    dcm[11][5][5] = t62;
    dcm[11][5][6] = t57;
    dcm[11][5][7] = t58;
    dcm[11][6][2] = t57;
    dcm[11][6][3] = t57;
    dcm[11][6][4] = t57;
    dcm[11][6][5] = t57;
    dcm[11][7][2] = t58;
    dcm[11][7][3] = t58;
    dcm[11][7][4] = t58;
    dcm[11][7][5] = t58;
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
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t4 = t2 * c3 - (t3 * s3);
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t5 = q11 - q12;
    let t6 = t3 * c3 + (t2 * s3);
    let q31 = zeta[9];
    let q32 = zeta[10];
    let q33 = zeta[11];
    let t7 = q33 + (q31 - q32);
    let y0 = zeta[1];
    [
        t4 + (x0 + (c0 * 0.8) + (t0 * 1.5) + (t2 * 1.2)) - (t1 * t5 * 2.0)
            - (t6 * t7 * 2.0),
        t6 + (y0 + (s0 * 0.8) + (t1 * 1.5) + (t3 * 1.2)) + (2.0 * (t0 * t5))
            + (2.0 * (t4 * t7)),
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
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t3 = t0 * c2 + (t2 * s2);
    let t4 = t2 * c2 - (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t5 = t3 * c3 + (t4 * s3);
    let t6 = -2.0 * t5;
    let t7 = 2.0 * t5;
    let t8 = 2.0 * t2;
    let t9 = t4 * c3 - (t3 * s3);
    let t10 = 2.0 * t9;
    let q31 = zeta[9];
    let q32 = zeta[10];
    let q33 = zeta[11];
    let t11 = q33 + (q31 - q32);
    let t12 = (-t5) - (t10 * t11);
    let t13 = t9 - (t7 * t11);
    let t14 = t12 - (t3 * 1.2);
    let t15 = t13 + (t4 * 1.2);
    let q11 = zeta[6];
    let q12 = zeta[7];
    let t16 = q11 - q12;
    let t17 = t14 - (t0 * 1.5) - (t8 * t16);
    let t18 = t15 + (t2 * 1.5) - (t1 * t16);
    jp[0][0] = 1.0;
    jp[0][1] = 0.0;
    jp[0][2] = t17 - (s0 * 0.8);
    jp[0][3] = t17;
    jp[0][4] = t14;
    jp[0][5] = t12;
    jp[0][6] = t0 * -2.0;
    jp[0][7] = t1;
    jp[0][8] = 0.0;
    jp[0][9] = t6;
    jp[0][10] = t7;
    jp[0][11] = t6;
    jp[1][0] = 0.0;
    jp[1][1] = 1.0;
    jp[1][2] = t18 + (c0 * 0.8);
    jp[1][3] = t18;
    jp[1][4] = t15;
    jp[1][5] = t13;
    jp[1][6] = t8;
    jp[1][7] = -2.0 * t2;
    jp[1][8] = 0.0;
    jp[1][9] = t10;
    jp[1][10] = -2.0 * t9;
    jp[1][11] = t10;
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
        2 => pinned_pinned(modal::LINK2_MODE1_BETA, x),
        3 => {
            clamped_free(
                modal::LINK3_MODE1_BETA,
                modal::LINK3_MODE1_SIGMA,
                modal::LINK3_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        4 => {
            clamped_free(
                modal::LINK3_MODE2_BETA,
                modal::LINK3_MODE2_SIGMA,
                modal::LINK3_MODE2_ONE_MINUS_SIGMA,
                x,
            )
        }
        5 => {
            clamped_free(
                modal::LINK3_MODE3_BETA,
                modal::LINK3_MODE3_SIGMA,
                modal::LINK3_MODE3_ONE_MINUS_SIGMA,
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
    pub const LINK1_MODE1_STIFFNESS: f64 = 293.0337983603244;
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
    pub const LINK1_MODE2_STIFFNESS: f64 = 11508.59421661324;
    /// Link 2, mode 1: wavenumber β (1/m).
    pub const LINK2_MODE1_BETA: f64 = 2.6179938779914944;
    /// Link 2, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE1_SIGMA: f64 = 0.0;
    /// Link 2, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE1_ONE_MINUS_SIGMA: f64 = 1.0;
    /// Link 2, mode 1: tip deflection φ(l).
    pub const LINK2_MODE1_TIP: f64 = 0.0;
    /// Link 2, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE1_INTEGRAL: f64 = 1.0803795793885274;
    /// Link 2, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE1_FIRST_MOMENT: f64 = 0.6482277476331164;
    /// Link 2, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE1_STIFFNESS: f64 = 2254.840070231538;
    /// Link 3, mode 1: wavenumber β (1/m).
    pub const LINK3_MODE1_BETA: f64 = 1.8751040687119611;
    /// Link 3, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK3_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 3, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK3_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 3, mode 1: tip deflection φ(l).
    pub const LINK3_MODE1_TIP: f64 = 2.0;
    /// Link 3, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK3_MODE1_INTEGRAL: f64 = 0.7829917560396257;
    /// Link 3, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK3_MODE1_FIRST_MOMENT: f64 = 0.5688257437099107;
    /// Link 3, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK3_MODE1_STIFFNESS: f64 = 370.87090104978563;
    /// Link 3, mode 2: wavenumber β (1/m).
    pub const LINK3_MODE2_BETA: f64 = 4.694091132974175;
    /// Link 3, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK3_MODE2_SIGMA: f64 = 1.0184673187592195;
    /// Link 3, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK3_MODE2_ONE_MINUS_SIGMA: f64 = -0.018467318759219403;
    /// Link 3, mode 2: tip deflection φ(l).
    pub const LINK3_MODE2_TIP: f64 = -2.0;
    /// Link 3, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK3_MODE2_INTEGRAL: f64 = 0.43393589511071906;
    /// Link 3, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK3_MODE2_FIRST_MOMENT: f64 = 0.0907667868863868;
    /// Link 3, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK3_MODE2_STIFFNESS: f64 = 14565.564555401135;
    /// Link 3, mode 3: wavenumber β (1/m).
    pub const LINK3_MODE3_BETA: f64 = 7.854757438237613;
    /// Link 3, mode 3: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK3_MODE3_SIGMA: f64 = 0.9992244965174283;
    /// Link 3, mode 3: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK3_MODE3_ONE_MINUS_SIGMA: f64 = 0.0007755034825717128;
    /// Link 3, mode 3: tip deflection φ(l).
    pub const LINK3_MODE3_TIP: f64 = 2.0;
    /// Link 3, mode 3: ∫₀ˡ φ dx (m).
    pub const LINK3_MODE3_INTEGRAL: f64 = 0.2544252968661059;
    /// Link 3, mode 3: ∫₀ˡ x φ dx (m²).
    pub const LINK3_MODE3_FIRST_MOMENT: f64 = 0.03241637436974442;
    /// Link 3, mode 3: modal stiffness EI β⁴ l (N/m).
    pub const LINK3_MODE3_STIFFNESS: f64 = 114196.38799174354;
}

/// Physical parameters of the model file.
pub mod parameters {
    /// Base mass m0 (kg).
    pub const BASE_MASS: f64 = 25.0;
    /// Base moment of inertia J0 (kg·m²).
    pub const BASE_INERTIA: f64 = 12.0;
    /// Base centre of mass to joint 1 (m).
    pub const JOINT_OFFSET: f64 = 0.8;
    /// Number of links.
    pub const LINKS: usize = 3;
    /// Link lengths l (m).
    pub const LENGTH: [f64; LINKS] = [1.5, 1.2, 1.0];
    /// Linear densities ρ (kg/m).
    pub const DENSITY: [f64; LINKS] = [3.0, 2.0, 1.5];
    /// Flexural rigidities EI (N·m²), 0 for rigid links.
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [80.0, 40.0, 30.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [2.0, 0.0, 0.7];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [2, 1, 3];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = [
        "clamped-free",
        "pinned-pinned",
        "clamped-free",
    ];
}
