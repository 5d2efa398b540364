//! The model's dynamics; see the crate documentation. Generated from models/chain4.toml; do not edit.
#![allow(clippy::approx_constant)]

/// Number of generalized coordinates.
pub const DOF: usize = 12;

/// Number of links.
pub const LINKS: usize = 4;

/// Number of joint angles θ1 … θN, one per link (θ0 of a free-floating base is a base coordinate).
pub const JOINTS: usize = LINKS;

/// Number of modal coordinates, all links together.
pub const MODES: usize = 5;

/// Modal coordinates of each link, from the base outwards.
pub const MODES_PER_LINK: [usize; LINKS] = [0, 1, 2, 2];

/// Link lengths l (m), from the base outwards: the range 0 ≤ x ≤ l of [`mode_shape`].
pub const LINK_LENGTHS: [f64; LINKS] = parameters::LENGTH;

/// Link of each modal coordinate (0-based), in ζ order: `ζ[MODE_START + k]` deflects link `MODE_LINK[k]`.
pub const MODE_LINK: [usize; MODES] = [1, 2, 2, 3, 3];

/// Base coordinates at the start of ζ: 3 (x0, y0, θ0) for a free-floating base, 0 for a fixed one.
pub const BASE_COORDINATES: usize = 3;

/// Index in ζ of θ1: ζ is ordered base, joints, then modes, so the joints are `ζ[JOINT_START..MODE_START]`.
pub const JOINT_START: usize = BASE_COORDINATES;

/// Index in ζ of the first modal coordinate: the modes, link by link, are `ζ[MODE_START..DOF]`.
pub const MODE_START: usize = BASE_COORDINATES + JOINTS;

const _: () = assert!(MODE_START + MODES == DOF);

/// Number of joint angles whose sine and cosine the functions take.
pub const ANGLES: usize = 5;

/// Coordinate names in ζ order: base, joints, then modes.
pub const COORDINATES: [&str; DOF] = [
    "x0",
    "y0",
    "theta0",
    "theta1",
    "theta2",
    "theta3",
    "theta4",
    "q21",
    "q31",
    "q32",
    "q41",
    "q42",
];

/// Positions in ζ of the joint angles of [`Trig`].
pub const ANGLE_INDICES: [usize; ANGLES] = [2, 3, 4, 5, 6];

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
    0.0,
    270.3140678205436,
    3293.3201326296826,
    52693.12212207492,
    423.94936105371005,
    16650.165243942774,
];

/// Largest payload mass the model file allows (kg): unbounded, the file sets no `[payload] max_mass`.
pub const MAX_PAYLOAD: f64 = f64::INFINITY;

/// Sines and cosines of the joint angles theta0, theta1, theta2, theta3, theta4, the only transcendental inputs.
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
        let (s4, c4) = sin_cos(zeta[6]);
        Trig {
            sin: [s0, s1, s2, s3, s4],
            cos: [c0, c1, c2, c3, c4],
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
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t0 * c2 + (t1 * s2);
    let t3 = t2 * -10.54047114613869;
    let t4 = t1 * c2 - (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t5 = t2 * c3 + (t4 * s3);
    let t6 = t5 * -1.9806958955456337;
    let t7 = t4 * c3 - (t2 * s3);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t8 = t5 * c4 + (t7 * s4);
    let t9 = t8 * -0.704692580435663;
    let t10 = t8 * -0.3905423055996471;
    let t11 = t4 * 10.54047114613869;
    let t12 = t7 * 1.9806958955456337;
    let t13 = t7 * c4 - (t5 * s4);
    let t14 = t13 * 0.704692580435663;
    let t15 = t13 * 0.3905423055996471;
    let t16 = c4 * 0.7751618384792294;
    let t17 = 0.4607488524050276 + t16;
    let t18 = c4 * 0.42959653615961185;
    let t19 = 0.07352109737797333 + t18;
    let t20 = c3 * 3.9613917910912675;
    let t21 = c3 * c4 - (s3 * s4);
    let t22 = t21 * 1.409385160871326;
    let t23 = t21 * 0.7810846111992942;
    let t24 = t2 * -2.0;
    let t25 = t8 * -2.0;
    let t26 = t8 * 2.0;
    let t27 = t4 * 2.0;
    let t28 = t13 * 2.0;
    let t29 = t13 * -2.0;
    let t30 = c4 * 2.2;
    let t31 = 1.8 + t30;
    let t32 = c4 * -2.2 - 1.8;
    let t33 = t21 * 4.0;
    let t34 = t21 * -4.0;
    let q41 = zeta[10];
    let q42 = zeta[11];
    let t35 = 0.704692580435663 * q41 + (0.3905423055996471 * q42);
    let t36 = t8 * -0.405 - (t13 * t35);
    let t37 = t13 * 0.405 - (t8 * t35);
    let q21 = zeta[7];
    let t38 = s3 * q21;
    let t39 = 1.0893827425500986
        + (c3 * 2.7729742537638873 + (3.9613917910912675 * t38));
    let t40 = q42 * q42;
    let t41 = 0.9 * (q41 * q41);
    let t42 = 0.9 * t40;
    let t43 = 0.24300000000000002 + (t41 + t42);
    let t44 = s3 * c4 + (c3 * s4);
    let t45 = 1.409385160871326 * q41 + (0.7810846111992942 * q42);
    let t46 = t21 * 0.81 - (t44 * t45);
    let t47 = q41 - q42;
    let t48 = t8 * -0.9 - (t28 * t47);
    let t49 = t13 * 0.9 - (t26 * t47);
    let t50 = q41 * (4.0 * q41 - (q42 * 8.0));
    let t51 = 4.0 * t40;
    let t52 = 0.81 + (t50 + t51);
    let t53 = t21 * 1.8 - (4.0 * (t44 * t47));
    let t54 = c2 * c3 - (s2 * s3);
    let t55 = t39 + (1.9806958955456337 * t54);
    let t56 = q21 * t44;
    let t57 = 0.4607488524050276
        + (t16 + (t21 * 0.986569612609928 + (1.409385160871326 * t56)));
    let t58 = 0.07352109737797333
        + (t18 + (t21 * 0.5467592278395059 + (0.7810846111992942 * t56)));
    let t59 = t48 - (t5 * 1.1);
    let t60 = t49 + (t7 * 1.1);
    let t61 = t53 + (c3 * 2.2);
    let t62 = 2.8 + t61;
    let t63 = 1.8 + (t30 + (t21 * 2.8 + (4.0 * t56)));
    let t64 = -t63;
    let q31 = zeta[8];
    let t65 = t36 - (t5 * 2.2) - (t12 * q31);
    let t66 = t37 + (t7 * 2.2) - (1.9806958955456337 * (t5 * q31));
    let t67 = s1 * c2 + (c1 * s2);
    let t68 = c1 * c2 - (s1 * s2);
    let t69 = c3 * t68 - (s3 * t67);
    let t70 = t55 + (1.9806958955456337 * t69);
    let t71 = s2 * c3 + (c2 * s3);
    let t72 = c4 * t54 - (s4 * t71);
    let t73 = t57 + (0.704692580435663 * t72);
    let t74 = t58 + (0.3905423055996471 * t72);
    let t75 = t46 + (c3 * 4.4) - (3.9613917910912675 * (s3 * q31));
    let t76 = 13.707246144178562 + t75;
    let t77 = t43 + (c4 * 0.44550000000000006)
        - (s4 * (0.7751618384792294 * q41 + (0.42959653615961185 * q42)));
    let t78 = t62 + (c2 * 2.0);
    let t79 = t63 + (2.0 * t72);
    let t80 = -t79;
    let t81 = s4 * t47;
    let t82 = c4 * 1.9800000000000002;
    let t83 = 4.4 * t81;
    let t84 = 2.0200000000000005 + (t50 + (t51 + t82) - t83);
    let t85 = t52 + (c4 * 0.9900000000000001) - (2.2 * t81);
    let t86 = c3 * t67 + (s3 * t68);
    let t87 = c4 * t69 - (s4 * t86);
    let t88 = t73 + (0.704692580435663 * t87);
    let t89 = t74 + (0.3905423055996471 * t87);
    let t90 = t76 + (c2 * 10.54047114613869);
    let t91 = t59 - (t2 * 1.4) - (t27 * q21);
    let t92 = t2 * q21;
    let t93 = t60 + (t4 * 1.4) - (2.0 * t92);
    let t94 = t78 + (2.0 * t68);
    let t95 = t79 + (2.0 * t87);
    let t96 = -t95;
    let t97 = t65 - (t2 * 7.909999999999999) - (t11 * q21);
    let t98 = t66 + (t4 * 7.909999999999999) - (10.54047114613869 * t92);
    let t99 = t90 + (10.54047114613869 * t68);
    let t100 = t44
        * (q21 * 0.81 - (q41 * 0.986569612609928) - (q42 * 0.5467592278395059));
    let t101 = t21 * (q21 * t45 + 0.567);
    let t102 = t101 + (t77 + t100);
    let q32 = zeta[9];
    let t103 = s4 * (q41 * 1.5503236769584587 + (q42 * 0.8591930723192237));
    let t104 = 2.2 * (q31 * q31);
    let t105 = 2.2 * (q32 * q32);
    let t106 = c4 * 0.8910000000000001;
    let t107 = 2.219333333333334 + (t42 + (t41 + (t104 + t105 + t106)) - t103);
    let t108 = t91 - t0;
    let t109 = t1 + t93;
    let t110 = t44 * (1.8 * q21 - (q41 * 2.8) + (q42 * 2.8));
    let t111 = q21 * t47;
    let t112 = t21 * (1.26 + (4.0 * t111));
    let t113 = t112 + (t85 + t110);
    let t114 = t97 - (t0 * 10.9);
    let t115 = t98 + (t1 * 10.9);
    let t116 = t108 - s0;
    let t117 = c0 + t109;
    let t118 = t114 - (s0 * 14.9);
    let t119 = t115 + (c0 * 14.9);
    let t120 = c4 * t71 + (s4 * t54);
    let t121 = t35 * t120;
    let t122 = 0.405 * t72;
    let t123 = t102 + t122 - t121;
    let t124 = t47 * t120;
    let t125 = 0.9 * t72;
    let t126 = 2.0 * t124;
    let t127 = t113 + t125 - t126;
    let t128 = t44 * (q21 * 3.6 - (q41 * 5.6) + (q42 * 5.6));
    let t129 = t21 * (2.52 + (8.0 * t111));
    let t130 = 4.0 * q21 + (s3 * 4.4);
    let t131 = c3 * 3.08;
    let t132 = t112 + (t110 + (t84 + (c3 * 1.54) + (2.2 * t38)));
    let t133 = c4 * t86 + (s4 * t69);
    let t134 = t35 * t133;
    let t135 = 0.405 * t87;
    let t136 = t123 + t135 - t134;
    let t137 = s3 * (q21 * 4.4 - (2.7729742537638873 * q31));
    let t138 = q21 * q31;
    let t139 = c3 * (3.08 + (3.9613917910912675 * t138));
    let t140 = t101 + (t100 + (t139 + (t107 + t137)));
    let t141 = t47 * t133;
    let t142 = 0.9 * t87;
    let t143 = 2.0 * t141;
    let t144 = t127 + t142 - t143;
    let t145 = s3 * (q21 * 8.8 - (q31 * 5.545948507527775));
    let t146 = c3 * (6.16 + (t138 * 7.922783582182535));
    let t147 = t44
        * (q21 * 1.62 - (q41 * 1.973139225219856) - (q42 * 1.0935184556790118));
    let t148 = t21
        * (q21 * (q41 * 2.818770321742652 + (q42 * 1.5621692223985884)) + 1.134);
    let t149 = t54 * 1.1;
    let t150 = t125 + (t132 + t149) - t126;
    let t151 = s2 * 4.0 - t130;
    let t152 = c2 * 2.8;
    let t153 = 2.2 * t54;
    let t154 = 1.8 * t72;
    let t155 = 4.0 * t124;
    let t156 = s2 * 2.0 - t130;
    let t157 = c2 * 1.4;
    let t158 = 3.98
        + (t129
            + (t128
                + (t50 + (t51 + (t82 + (t125 + (t131 + (t149 + t157))))) - t83 - t126))
            - (q21 * t156));
    let t159 = 2.2 * q31;
    let t160 = 1.9806958955456337 * t71 - t159;
    let t161 = q31 * t160;
    let t162 = 2.219333333333334
        + (t101
            + (t100
                + (t139
                    + (t137
                        + (t42 + (t41 + (t106 + (t122 + (t105 + t153)))) - t103
                            - t121)))) - t161);
    let t163 = 1.1 * t69;
    let t164 = t142 + (t150 + t163) - t143;
    let t165 = t45 * t120;
    let t166 = 3.9613917910912675 * t71 - t159;
    let t167 = 19.1 * q21;
    let t168 = s2 * 21.08094229227738 - t167;
    let t169 = c2 * 15.819999999999999;
    let t170 = t54 * 4.4;
    let t171 = 0.81 * t72;
    let t172 = s2 * 10.54047114613869 - t167;
    let t173 = c2 * 7.909999999999999;
    let t174 = 12.149999999999999
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42 + (t41 + (t106 + (t122 + (t105 + (t153 + t173)))))
                            - t103)))) - t121 - t161 - (q21 * t172));
    let t175 = 1.9806958955456337 * t86;
    let t176 = q31 * (t160 + t175);
    let t177 = 2.2 * t69;
    let t178 = 2.219333333333334
        + (t101
            + (t100
                + (t139
                    + (t137
                        + (t42
                            + (t41 + (t106 + (t122 + (t135 + (t105 + (t153 + t177))))))
                            - t103 - t134 - t176 - t121)))));
    let t179 = 2.0 * t67;
    let t180 = t68 * 1.4;
    let t181 = 3.98
        + (t129
            + (t128
                + (t50
                    + (t51
                        + (t82
                            + (t125
                                + (t142 + (t131 + (t149 + (t163 + (t157 + t180)))))))) - t83
                    - t126 - t143)) - (q21 * (t156 + t179)));
    let t182 = 4.98
        + (t129
            + (t128
                + (t50
                    + (t51
                        + (t82
                            + (t154
                                + (t142
                                    + (t131 + (t153 + (t163 + (t152 + (c1 + t180))))))))) - t83
                    - t155 - t143)) - (q21 * (t151 + t179)));
    let t183 = 10.54047114613869 * t67;
    let t184 = t68 * 7.909999999999999;
    let t185 = 12.149999999999999
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42
                            + (t41
                                + (t106
                                    + (t122
                                        + (t135 + (t105 + (t153 + (t177 + (t173 + t184))))))))
                            - t103)))) - t134 - t176 - (q21 * (t172 + t183)) - t121);
    let t186 = 22.216666666666665
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42
                            + (t41
                                + (t106
                                    + (t171
                                        + (t135
                                            + (t105
                                                + (t170 + (t177 + (t169 + (t184 + (c1 * 10.9))))))))))
                            - t103 - t165)))) - (q31 * (t166 + t175))
            - (q21 * (t168 + t183)) - t134);
    m0[0][0] = 44.9;
    m0[0][1] = 0.0;
    m0[0][2] = t118;
    m0[0][3] = t114;
    m0[0][4] = t97;
    m0[0][5] = t65;
    m0[0][6] = t36;
    m0[0][7] = t3;
    m0[0][8] = t6;
    m0[0][9] = 0.0;
    m0[0][10] = t9;
    m0[0][11] = t10;
    m0[1][0] = 0.0;
    m0[1][1] = 44.9;
    m0[1][2] = t119;
    m0[1][3] = t115;
    m0[1][4] = t98;
    m0[1][5] = t66;
    m0[1][6] = t37;
    m0[1][7] = t11;
    m0[1][8] = t12;
    m0[1][9] = 0.0;
    m0[1][10] = t14;
    m0[1][11] = t15;
    m0[2][0] = t118;
    m0[2][1] = t119;
    m0[2][2] = 57.11666666666667
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42
                            + (t41
                                + (t106
                                    + (t171
                                        + (t105
                                            + (t170
                                                + (t169 + (c1 * 21.8 + (t68 * 15.819999999999999))
                                                    + (t69 * 4.4))) + (0.81 * t87)))))
                            - (q31 * (t166 + (3.9613917910912675 * t86)))
                            - (q21 * (t168 + (t67 * 21.08094229227738))) - t103 - t165
                            - (t45 * t133))))));
    m0[2][3] = t186;
    m0[2][4] = t185;
    m0[2][5] = t178;
    m0[2][6] = t136;
    m0[2][7] = t99;
    m0[2][8] = t70;
    m0[2][9] = -0.5446913712750493;
    m0[2][10] = t88;
    m0[2][11] = t89;
    m0[3][0] = t114;
    m0[3][1] = t115;
    m0[3][2] = t186;
    m0[3][3] = 22.216666666666665
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42 + (t41 + (t106 + (t105 + (t169 + t170) + t171))) - t103
                            - t165)))) - (q31 * t166) - (q21 * t168));
    m0[3][4] = t174;
    m0[3][5] = t162;
    m0[3][6] = t123;
    m0[3][7] = t90;
    m0[3][8] = t55;
    m0[3][9] = -0.5446913712750493;
    m0[3][10] = t73;
    m0[3][11] = t74;
    m0[4][0] = t97;
    m0[4][1] = t98;
    m0[4][2] = t185;
    m0[4][3] = t174;
    m0[4][4] = 12.149999999999999
        + (t148
            + (t147
                + (t146
                    + (t145
                        + (t42 + (t41 + (t106 + (t105 + (t104 + (19.1 * (q21 * q21))))))
                            - t103)))));
    m0[4][5] = t140;
    m0[4][6] = t102;
    m0[4][7] = t76;
    m0[4][8] = t39;
    m0[4][9] = -0.5446913712750493;
    m0[4][10] = t57;
    m0[4][11] = t58;
    m0[5][0] = t65;
    m0[5][1] = t66;
    m0[5][2] = t178;
    m0[5][3] = t162;
    m0[5][4] = t140;
    m0[5][5] = t107;
    m0[5][6] = t77;
    m0[5][7] = t75;
    m0[5][8] = 1.0893827425500986;
    m0[5][9] = -0.5446913712750493;
    m0[5][10] = t17;
    m0[5][11] = t19;
    m0[6][0] = t36;
    m0[6][1] = t37;
    m0[6][2] = t136;
    m0[6][3] = t123;
    m0[6][4] = t102;
    m0[6][5] = t77;
    m0[6][6] = t43;
    m0[6][7] = t46;
    m0[6][8] = 0.0;
    m0[6][9] = 0.0;
    m0[6][10] = 0.4607488524050276;
    m0[6][11] = 0.07352109737797333;
    m0[7][0] = t3;
    m0[7][1] = t11;
    m0[7][2] = t99;
    m0[7][3] = t90;
    m0[7][4] = t76;
    m0[7][5] = t75;
    m0[7][6] = t46;
    m0[7][7] = 19.1;
    m0[7][8] = t20;
    m0[7][9] = 0.0;
    m0[7][10] = t22;
    m0[7][11] = t23;
    m0[8][0] = t6;
    m0[8][1] = t12;
    m0[8][2] = t70;
    m0[8][3] = t55;
    m0[8][4] = t39;
    m0[8][5] = 1.0893827425500986;
    m0[8][6] = 0.0;
    m0[8][7] = t20;
    m0[8][8] = 2.2;
    m0[8][9] = 0.0;
    m0[8][10] = 0.0;
    m0[8][11] = 0.0;
    m0[9][0] = 0.0;
    m0[9][1] = 0.0;
    m0[9][2] = -0.5446913712750493;
    m0[9][3] = -0.5446913712750493;
    m0[9][4] = -0.5446913712750493;
    m0[9][5] = -0.5446913712750493;
    m0[9][6] = 0.0;
    m0[9][7] = 0.0;
    m0[9][8] = 0.0;
    m0[9][9] = 2.2;
    m0[9][10] = 0.0;
    m0[9][11] = 0.0;
    m0[10][0] = t9;
    m0[10][1] = t14;
    m0[10][2] = t88;
    m0[10][3] = t73;
    m0[10][4] = t57;
    m0[10][5] = t17;
    m0[10][6] = 0.4607488524050276;
    m0[10][7] = t22;
    m0[10][8] = 0.0;
    m0[10][9] = 0.0;
    m0[10][10] = 0.9;
    m0[10][11] = 0.0;
    m0[11][0] = t10;
    m0[11][1] = t15;
    m0[11][2] = t89;
    m0[11][3] = t74;
    m0[11][4] = t58;
    m0[11][5] = t19;
    m0[11][6] = 0.07352109737797333;
    m0[11][7] = t23;
    m0[11][8] = 0.0;
    m0[11][9] = 0.0;
    m0[11][10] = 0.0;
    m0[11][11] = 0.9;
    cm[0][0] = 1.0;
    cm[0][1] = 0.0;
    cm[0][2] = t116;
    cm[0][3] = t108;
    cm[0][4] = t91;
    cm[0][5] = t59;
    cm[0][6] = t48;
    cm[0][7] = t24;
    cm[0][8] = 0.0;
    cm[0][9] = 0.0;
    cm[0][10] = t25;
    cm[0][11] = t26;
    cm[1][0] = 0.0;
    cm[1][1] = 1.0;
    cm[1][2] = t117;
    cm[1][3] = t109;
    cm[1][4] = t93;
    cm[1][5] = t60;
    cm[1][6] = t49;
    cm[1][7] = t27;
    cm[1][8] = 0.0;
    cm[1][9] = 0.0;
    cm[1][10] = t28;
    cm[1][11] = t29;
    cm[2][0] = t116;
    cm[2][1] = t117;
    cm[2][2] = 5.98
        + (t129
            + (t128
                + (t50
                    + (t51
                        + (t82
                            + (t154
                                + (t131
                                    + (t153 + (t177 + (t152 + (c1 * 2.0 + (2.8 * t68)))))
                                    + (1.8 * t87))))) - (q21 * (t151 + (4.0 * t67))) - t83
                    - t155 - (4.0 * t141))));
    cm[2][3] = t182;
    cm[2][4] = t181;
    cm[2][5] = t164;
    cm[2][6] = t144;
    cm[2][7] = t94;
    cm[2][8] = 0.0;
    cm[2][9] = 0.0;
    cm[2][10] = t95;
    cm[2][11] = t96;
    cm[3][0] = t108;
    cm[3][1] = t109;
    cm[3][2] = t182;
    cm[3][3] = 4.98
        + (t129
            + (t128 + (t50 + (t51 + (t82 + (t131 + (t152 + t153) + t154))) - t83 - t155))
            - (q21 * t151));
    cm[3][4] = t158;
    cm[3][5] = t150;
    cm[3][6] = t127;
    cm[3][7] = t78;
    cm[3][8] = 0.0;
    cm[3][9] = 0.0;
    cm[3][10] = t79;
    cm[3][11] = t80;
    cm[4][0] = t91;
    cm[4][1] = t93;
    cm[4][2] = t181;
    cm[4][3] = t158;
    cm[4][4] = 3.98
        + (q21 * t130 + (t129 + (t128 + (t50 + (t51 + (t82 + t131)) - t83))));
    cm[4][5] = t132;
    cm[4][6] = t113;
    cm[4][7] = t62;
    cm[4][8] = 0.0;
    cm[4][9] = 0.0;
    cm[4][10] = t63;
    cm[4][11] = t64;
    cm[5][0] = t59;
    cm[5][1] = t60;
    cm[5][2] = t164;
    cm[5][3] = t150;
    cm[5][4] = t132;
    cm[5][5] = t84;
    cm[5][6] = t85;
    cm[5][7] = t61;
    cm[5][8] = 0.0;
    cm[5][9] = 0.0;
    cm[5][10] = t31;
    cm[5][11] = t32;
    cm[6][0] = t48;
    cm[6][1] = t49;
    cm[6][2] = t144;
    cm[6][3] = t127;
    cm[6][4] = t113;
    cm[6][5] = t85;
    cm[6][6] = t52;
    cm[6][7] = t53;
    cm[6][8] = 0.0;
    cm[6][9] = 0.0;
    cm[6][10] = 1.8;
    cm[6][11] = -1.8;
    cm[7][0] = t24;
    cm[7][1] = t27;
    cm[7][2] = t94;
    cm[7][3] = t78;
    cm[7][4] = t62;
    cm[7][5] = t61;
    cm[7][6] = t53;
    cm[7][7] = 4.0;
    cm[7][8] = 0.0;
    cm[7][9] = 0.0;
    cm[7][10] = t33;
    cm[7][11] = t34;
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
    cm[9][0] = 0.0;
    cm[9][1] = 0.0;
    cm[9][2] = 0.0;
    cm[9][3] = 0.0;
    cm[9][4] = 0.0;
    cm[9][5] = 0.0;
    cm[9][6] = 0.0;
    cm[9][7] = 0.0;
    cm[9][8] = 0.0;
    cm[9][9] = 0.0;
    cm[9][10] = 0.0;
    cm[9][11] = 0.0;
    cm[10][0] = t25;
    cm[10][1] = t28;
    cm[10][2] = t95;
    cm[10][3] = t79;
    cm[10][4] = t63;
    cm[10][5] = t31;
    cm[10][6] = 1.8;
    cm[10][7] = t33;
    cm[10][8] = 0.0;
    cm[10][9] = 0.0;
    cm[10][10] = 4.0;
    cm[10][11] = -4.0;
    cm[11][0] = t26;
    cm[11][1] = t29;
    cm[11][2] = t96;
    cm[11][3] = t80;
    cm[11][4] = t64;
    cm[11][5] = t32;
    cm[11][6] = -1.8;
    cm[11][7] = t34;
    cm[11][8] = 0.0;
    cm[11][9] = 0.0;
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
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t7 = t2 * c3 - (t6 * s3);
    let theta3_dot = zeta_dot[5];
    let t8 = t4 + theta3_dot;
    let t9 = t6 * c3 + (t2 * s3);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t10 = t7 * c4 - (t9 * s4);
    let theta4_dot = zeta_dot[6];
    let t11 = t8 + theta4_dot;
    let t12 = t10 * t11;
    let t13 = -t12;
    let t14 = -(t4 * t6);
    let t15 = t9 * c4 + (t7 * s4);
    let t16 = t11 * t15;
    let t17 = -t16;
    let q21 = zeta[7];
    let t18 = s1 * c2 + (c1 * s2);
    let t19 = s3 * c4 + (c3 * s4);
    let q31 = zeta[8];
    let t20 = c3 * q31;
    let q41 = zeta[10];
    let t21 = c3 * c4 - (s3 * s4);
    let t22 = q41 * t21;
    let q42 = zeta[11];
    let t23 = t21 * q42;
    let t24 = q21 * 19.1;
    let t25 = 10.54047114613869 * t18;
    let t26 = s2 * 10.54047114613869;
    let t27 = s3 * 4.4;
    let t28 = t19 * 0.81;
    let t29 = t20 * 3.9613917910912675;
    let t30 = t22 * 1.409385160871326;
    let t31 = t23 * 0.7810846111992942;
    let t32 = c1 * c2 - (s1 * s2);
    let t33 = c3 * t18 + (s3 * t32);
    let t34 = s2 * c3 + (c2 * s3);
    let t35 = c3 * q21;
    let t36 = q31 * 2.2;
    let t37 = 1.9806958955456337 * t34;
    let t38 = s3 * 2.7729742537638873;
    let t39 = 3.9613917910912675 * t35;
    let t40 = t36 - (1.9806958955456337 * t33) - t37 - t38 + t39;
    let q32 = zeta[9];
    let t41 = t8 * q32;
    let t42 = 2.2 * t41;
    let t43 = c3 * t32 - (s3 * t18);
    let t44 = c4 * t33 + (s4 * t43);
    let t45 = c2 * c3 - (s2 * s3);
    let t46 = c4 * t34 + (s4 * t45);
    let t47 = q21 * t21;
    let t48 = q41 * 0.9;
    let t49 = 0.704692580435663 * t46;
    let t50 = t19 * 0.986569612609928;
    let t51 = s4 * 0.7751618384792294;
    let t52 = 1.409385160871326 * t47;
    let t53 = t48 - (0.704692580435663 * t44) - t49 - t50 - t51 + t52;
    let t54 = q42 * 0.9;
    let t55 = 0.3905423055996471 * t46;
    let t56 = t19 * 0.5467592278395059;
    let t57 = s4 * 0.42959653615961185;
    let t58 = 0.7810846111992942 * t47;
    let t59 = t54 - (0.3905423055996471 * t44) - t55 - t56 - t57 + t58;
    let t60 = t31 + (t30 + (t29 + (t28 + (t27 + (t24 - t26)))));
    let t61 = t39 + (t36 - t37 - t38);
    let t62 = t52 + (t48 - t49 - t50 - t51);
    let t63 = t58 + (t54 - t55 - t56 - t57);
    let t64 = t31 + (t30 + (t29 + (t28 + (t24 + t27))));
    let t65 = t39 + (t36 - t38);
    let t66 = t52 + (t48 - t50 - t51);
    let t67 = t58 + (t54 - t56 - t57);
    let t68 = t31 + (t30 + (t29 + (t27 + t28)));
    let t69 = t48 - t51;
    let t70 = t54 - t57;
    let q41_dot = zeta_dot[10];
    let q42_dot = zeta_dot[11];
    let t71 = 0.9 * (q41 * q41_dot + (q42 * q42_dot));
    let t72 = t31 + (t28 + t30);
    let t73 = t11 * t19;
    let t74 = -t73;
    let t75 = 2.2 * (-t41);
    let t76 = t4 * t19;
    let t77 = q21 * 4.0;
    let t78 = t18 * 2.0;
    let t79 = s2 * 2.0;
    let t80 = s3 * 2.2;
    let t81 = t19 * 1.8;
    let t82 = q41 * 4.0;
    let t83 = q42 * 4.0;
    let t84 = t82 - t83;
    let t85 = t46 * 2.0;
    let t86 = t19 * 2.8;
    let t87 = s4 * 2.2;
    let t88 = t21 * t77;
    let t89 = t84 - (t44 * 2.0) - t85 - t86 - t87 + t88;
    let t90 = -t89;
    let t91 = t21 * t82;
    let t92 = t21 * t83;
    let t93 = t81 + (t80 + (t77 - t79)) + t91 - t92;
    let t94 = t88 + (t84 - t85 - t86 - t87);
    let t95 = -t94;
    let t96 = t91 + (t81 + (t77 + t80)) - t92;
    let t97 = t88 + (t84 - t86 - t87);
    let t98 = -t97;
    let t99 = t91 + (t80 + t81) - t92;
    let t100 = t84 - t87;
    let t101 = -t100;
    let t102 = t81 + t91 - t92;
    let t103 = t11 * t84;
    let t104 = t11 * (-t84);
    let t105 = 0.704692580435663 * q41_dot + (0.3905423055996471 * q42_dot);
    let t106 = t10 * t105;
    let t107 = t15 * q41;
    let t108 = t15 * q42;
    let t109 = t10 * 0.405;
    let t110 = 0.704692580435663 * t107 - t109 + (0.3905423055996471 * t108);
    let t111 = t15 * t105;
    let t112 = t10 * q41;
    let t113 = t10 * q42;
    let t114 = t15 * -0.405;
    let t115 = t114 - (0.704692580435663 * t112) - (0.3905423055996471 * t113);
    let t116 = c4 * q41;
    let t117 = c4 * q42;
    let t118 = s4 * 0.44550000000000006 + (0.7751618384792294 * t116)
        + (0.42959653615961185 * t117);
    let t119 = t19 * (1.409385160871326 * q41_dot + (0.7810846111992942 * q42_dot));
    let t120 = -t69;
    let t121 = theta4_dot * t48;
    let t122 = -t70;
    let t123 = theta4_dot * t54;
    let t124 = q41_dot - q42_dot;
    let t125 = t10 * 0.9;
    let t126 = 2.0 * t107 - t125 - (2.0 * t108);
    let t127 = 2.0 * (t10 * t124);
    let t128 = 2.0 * t113 - (t15 * 0.9) - (2.0 * t112);
    let t129 = 2.0 * (t15 * t124);
    let t130 = q41 - q42;
    let t131 = -t130;
    let t132 = 4.0 * (q41_dot * t130) + (4.0 * (q42_dot * t131));
    let t133 = 4.0 * (t19 * t124);
    let t134 = 4.0 * (theta4_dot * t131);
    let t135 = 4.0 * (theta4_dot * t130);
    let t136 = t53 * q41_dot;
    let t137 = t59 * q42_dot;
    let t138 = c4 * t43 - (s4 * t33);
    let t139 = q41 * t138;
    let t140 = q42 * t138;
    let t141 = c4 * t45 - (s4 * t34);
    let t142 = q41 * t141;
    let t143 = q42 * t141;
    let t144 = t19 * (q21 * q41);
    let t145 = t19 * (q21 * q42);
    let t146 = 0.81 * t47 - t118;
    let t147 = t44 * 0.405;
    let t148 = t46 * 0.405;
    let t149 = t19 * 0.567;
    let t150 = 0.704692580435663 * t142;
    let t151 = 0.3905423055996471 * t143;
    let t152 = 1.409385160871326 * t144;
    let t153 = t22 * 0.986569612609928;
    let t154 = 0.7810846111992942 * t145;
    let t155 = t23 * 0.5467592278395059;
    let t156 = t62 * q41_dot;
    let t157 = t63 * q42_dot;
    let t158 = t146 - t148 - t149 - t150 - t151 - t152 - t153 - t154 - t155;
    let t159 = t66 * q41_dot;
    let t160 = t67 * q42_dot;
    let t161 = t146 - t149 - t152 - t153 - t154 - t155;
    let t162 = t69 * q41_dot;
    let t163 = t70 * q42_dot;
    let q21_dot = zeta_dot[7];
    let t164 = -t65;
    let t165 = 3.9613917910912675 * (s3 * q21_dot);
    let t166 = theta3_dot * t36;
    let t167 = 2.0 * (t15 * t130) - t125;
    let t168 = theta4_dot * t167;
    let t169 = t7 * 1.1;
    let t170 = t126 - t169;
    let t171 = t15 * -0.9 - (2.0 * (t10 * t130));
    let t172 = theta4_dot * t171;
    let t173 = t9 * 1.1;
    let t174 = t128 - t173;
    let t175 = 2.0 * t140;
    let t176 = t44 * 0.9;
    let t177 = t46 * 0.9;
    let t178 = t19 * 1.26;
    let t179 = s4 * 0.9900000000000001;
    let t180 = 2.0 * t139;
    let t181 = 2.0 * t142;
    let t182 = 2.0 * t143;
    let t183 = t47 * 1.8;
    let t184 = 4.0 * t144;
    let t185 = t22 * 2.8;
    let t186 = 4.0 * t145;
    let t187 = t23 * 2.8;
    let t188 = 2.2 * t116;
    let t189 = 2.2 * t117;
    let t190 = q41_dot * t89 + (q42_dot * t90);
    let t191 = t189
        + (t187 + (t186 + (t183 + (t182 - t177 - t178 - t179 - t181) - t184 - t185))
            - t188);
    let t192 = q41_dot * t94 + (q42_dot * t95);
    let t193 = t189 + (t187 + (t186 + (t183 - t178 - t179 - t184 - t185)) - t188);
    let t194 = q41_dot * t97 + (q42_dot * t98);
    let t195 = s4 * -0.9900000000000001 - (2.2 * (c4 * t130));
    let t196 = q41_dot * t100 + (q42_dot * t101);
    let t197 = theta4_dot * t195 + t196;
    let t198 = t189 - t179 - t188;
    let t199 = t19 * -1.8 - (4.0 * (t21 * t130));
    let t200 = theta4_dot * t199;
    let q31_dot = zeta_dot[8];
    let t201 = 0.704692580435663 * q41;
    let t202 = 0.3905423055996471 * q42;
    let t203 = t201 + t202;
    let t204 = t15 * t203 - t109;
    let t205 = theta4_dot * t204;
    let t206 = t7 * 2.2;
    let t207 = 1.9806958955456337 * (t9 * q31);
    let t208 = t110 - t206 + t207;
    let t209 = 1.9806958955456337 * (t7 * q31_dot);
    let t210 = t114 - (t10 * t203);
    let t211 = theta4_dot * t210;
    let t212 = t9 * 2.2;
    let t213 = 1.9806958955456337 * (t7 * q31);
    let t214 = t115 - t212 - t213;
    let t215 = 1.9806958955456337 * (t9 * q31_dot);
    let t216 = q41 * 1.409385160871326 + (q42 * 0.7810846111992942);
    let t217 = t19 * -0.81 - (t21 * t216);
    let t218 = theta4_dot * t217;
    let t219 = 3.9613917910912675 * (s3 * q31_dot);
    let t220 = theta2_dot * t164;
    let t221 = -t61;
    let t222 = theta3_dot * t120;
    let t223 = t19 * q21_dot;
    let t224 = -t66;
    let t225 = 1.409385160871326 * t223;
    let t226 = theta3_dot * t122;
    let t227 = -t67;
    let t228 = 0.7810846111992942 * t223 - t123;
    let t229 = t19 * (1.26 + (t77 * t130));
    let t230 = q21 * 1.8;
    let t231 = q41 * 2.8;
    let t232 = q42 * 2.8;
    let t233 = t21 * (t230 - t231 + t232);
    let t234 = 2.0 * (t130 * t138);
    let t235 = 2.0 * (t130 * t141);
    let t236 = t233 + (t195 - t176 - t177 - t234 - t235 - t229);
    let t237 = theta4_dot * t236;
    let t238 = t33 * 1.1;
    let t239 = t34 * 1.1;
    let t240 = s3 * 1.54;
    let t241 = t35 * 2.2;
    let t242 = t21 * t230;
    let t243 = t21 * t231;
    let t244 = t21 * t232;
    let t245 = t233 + (t195 - t177 - t235 - t229);
    let t246 = theta4_dot * t245;
    let t247 = t244
        + (t186
            + (t242 + (t241 + (t182 - t239 - t240 - t177 - t178 - t181)) - t184 - t243));
    let t248 = t233 + (t195 - t229);
    let t249 = theta4_dot * t248;
    let t250 = t241 - t240;
    let t251 = t244 + (t186 + (t242 + (t250 - t178) - t184 - t243));
    let t252 = t199 - t80;
    let t253 = theta3_dot * t252;
    let t254 = theta3_dot * t101;
    let t255 = 4.0 * t223;
    let t256 = theta3_dot * t100;
    let q32_dot = zeta_dot[9];
    let t257 = s4 * -0.44550000000000006
        - (c4 * (q41 * 0.7751618384792294 + (q42 * 0.42959653615961185)));
    let t258 = 2.2 * (q32 * q32_dot);
    let t259 = theta4_dot * t257 + (t163 + (t162 + (t258 + (t36 * q31_dot))));
    let t260 = theta3_dot * (-t257);
    let t261 = q21_dot * (-t217);
    let t262 = t48 * q41_dot + (t54 * q42_dot);
    let t263 = t217 - t27 - t29;
    let t264 = theta3_dot * t263;
    let t265 = theta2_dot * t224;
    let t266 = -t62;
    let t267 = theta2_dot * t227;
    let t268 = -t63;
    let t269 = t2 * q21_dot;
    let t270 = t167 - t169;
    let t271 = theta3_dot * t270;
    let t272 = t6 * q21;
    let t273 = t2 * 1.4;
    let t274 = 2.0 * t272;
    let t275 = t170 - t273 + t274;
    let t276 = 2.0 * t269;
    let t277 = t6 * q21_dot;
    let t278 = t171 - t173;
    let t279 = theta3_dot * t278;
    let t280 = t2 * q21;
    let t281 = t6 * 1.4;
    let t282 = 2.0 * t280;
    let t283 = t174 - t281 - t282;
    let t284 = 2.0 * t277;
    let t285 = t233 + (t250 - t229);
    let t286 = t77 - t252;
    let t287 = q21_dot * t286 + (t249 + (t194 + (theta3_dot * t285)));
    let t288 = q21_dot * (-t252);
    let t289 = theta3_dot * (-t195);
    let t290 = q21_dot * (-t199);
    let t291 = theta2_dot * (-t286);
    let t292 = theta2_dot * t98;
    let t293 = theta2_dot * t97;
    let t294 = t207 + (t204 - t206);
    let t295 = theta3_dot * t294;
    let t296 = t2 * 7.909999999999999;
    let t297 = 10.54047114613869 * t272;
    let t298 = t208 - t296 + t297;
    let t299 = 10.54047114613869 * t269;
    let t300 = t210 - t212 - t213;
    let t301 = theta3_dot * t300;
    let t302 = t6 * 7.909999999999999;
    let t303 = 10.54047114613869 * t280;
    let t304 = t214 - t302 - t303;
    let t305 = 10.54047114613869 * t277;
    let t306 = t138 * t203;
    let t307 = t141 * t203;
    let t308 = t19 * (0.567 + (q21 * t216));
    let t309 = q21 * 0.81;
    let t310 = q41 * 0.986569612609928;
    let t311 = q42 * 0.5467592278395059;
    let t312 = t21 * (t309 - t310 - t311);
    let t313 = t312 + (t257 - t147 - t148 - t306 - t307 - t308);
    let t314 = theta4_dot * t313;
    let t315 = q21 * q31;
    let t316 = 4.4 * t35;
    let t317 = t33 * 2.2;
    let t318 = t34 * 2.2;
    let t319 = s3 * 3.08;
    let t320 = 1.9806958955456337 * (q31 * t43);
    let t321 = t138 * t201;
    let t322 = t138 * t202;
    let t323 = 1.9806958955456337 * (q31 * t45);
    let t324 = t141 * t201;
    let t325 = t141 * t202;
    let t326 = 3.9613917910912675 * (s3 * t315);
    let t327 = t20 * 2.7729742537638873;
    let t328 = t21 * t309;
    let t329 = t21 * t310;
    let t330 = t21 * t311;
    let t331 = t137 + (t136 + (t258 + (t40 * q31_dot)));
    let t332 = t312 + (t257 - t148 - t307 - t308);
    let t333 = theta4_dot * t332;
    let t334 = t328
        + (t316 - t318 - t319 - t148 - t149 - t323 - t324 - t325 - t326 - t327) - t152
        - t329 - t154 - t330;
    let t335 = t157 + (t156 + (t258 + (t61 * q31_dot)));
    let t336 = t312 + (t257 - t308);
    let t337 = theta4_dot * t336;
    let t338 = t328 + (t316 - t319 - t149 - t326 - t327) - t152 - t329 - t154 - t330;
    let t339 = t160 + (t159 + (t258 + (t65 * q31_dot)));
    let t340 = theta2_dot * (-t336);
    let t341 = t263 - t24;
    let t342 = theta2_dot * t341;
    let t343 = t274 + (t270 - t273);
    let t344 = theta2_dot * t343;
    let t345 = t278 - t281 - t282;
    let t346 = theta2_dot * t345;
    let t347 = t285 - t238 - t239 - t176 - t177 - t234 - t235;
    let t348 = theta3_dot * t347;
    let t349 = t286 - t78 - t79;
    let t350 = q21_dot * t349;
    let t351 = q21 * t32;
    let t352 = c2 * q21;
    let t353 = t18 * 1.4;
    let t354 = s2 * 1.4;
    let t355 = 2.0 * t351;
    let t356 = 2.0 * t352;
    let t357 = s2 * -1.4 - t239 - t177 - t356 - t235;
    let t358 = t285 - t239 - t177 - t235;
    let t359 = theta3_dot * t358;
    let t360 = t286 - t79;
    let t361 = q21_dot * t360;
    let t362 = t361 + (t246 + (t359 + (t192 + (theta2_dot * t357))));
    let t363 = t182 - t354 - t239 - t177 - t356 - t181;
    let t364 = theta2_dot * (-t285);
    let t365 = theta2_dot * (-t248);
    let t366 = t297 + (t294 - t296);
    let t367 = theta2_dot * t366;
    let t368 = t1 * 10.9;
    let t369 = t300 - t302 - t303;
    let t370 = theta2_dot * t369;
    let t371 = t0 * 10.9;
    let t372 = t312
        + (c3 * (q21 * 4.4 - (q31 * 2.7729742537638873))
            - (s3 * (3.08 + (3.9613917910912675 * t315))) - t308);
    let t373 = q21_dot * (-t341) + (t337 + (t339 + (theta3_dot * t372)));
    let t374 = q21_dot * (-t263);
    let t375 = t26 + (t25 + t341);
    let t376 = t26 + t341;
    let t377 = (-s1) - t353 - t238 - t176 - t355 - t234;
    let t378 = q21 * (c2 + t32);
    let t379 = t18 * -1.4 - t354 - t238 - t239 - t176 - t177 - (2.0 * t378) - t234
        - t235;
    let t380 = theta2_dot * t379;
    let t381 = 1.9806958955456337 * (q31 * (t43 + t45));
    let t382 = t372 - t317 - t318 - t147 - t148 - t306 - t381 - t307;
    let t383 = theta3_dot * t382;
    let t384 = q21_dot * (-t375);
    let t385 = t18 * -7.909999999999999 - (s2 * 7.909999999999999) - t317 - t318 - t147
        - t148;
    let t386 = 10.54047114613869 * t351;
    let t387 = 10.54047114613869 * t352;
    let t388 = s2 * -7.909999999999999 - t318 - t148 - t387 - t323;
    let t389 = t388 - t307;
    let t390 = t372 - t318 - t148 - t323 - t307;
    let t391 = theta3_dot * t390;
    let t392 = q21_dot * (-t376);
    let t393 = t392 + (t333 + (t391 + (t335 + (theta2_dot * t389))));
    let t394 = t388 - t324 - t325;
    let t395 = theta2_dot * (-t372);
    let t396 = s1 * -10.9 - (t18 * 7.909999999999999) - t317 - t147 - t386 - t320;
    let t397 = t396 - t306;
    let t398 = t385 - t306 - t381 - (10.54047114613869 * t378) - t307;
    let t399 = theta2_dot * t398;
    h0[0][0] = 0.0;
    h0[0][1] = 0.0;
    h0[0][2] = t205
        + (t295
            + (t367
                + (theta1_dot * (t366 - t368)
                    + (theta0_dot * (t366 - (c0 * 14.9) - t368) - t299 - t209)))) - t106;
    h0[0][3] = t3 * (t298 - t368) + (t205 + (t295 + (t367 - t299 - t209)) - t106);
    h0[0][4] = t4 * t298 + (t205 + (t295 - t299 - t209) - t106);
    h0[0][5] = t8 * t208 + (t205 - t209 - t106);
    h0[0][6] = t11 * t110 - t106;
    h0[0][7] = t5 * 10.54047114613869;
    h0[0][8] = (-(t7 * t8)) * 1.9806958955456337;
    h0[0][9] = 0.0;
    h0[0][10] = t13 * 0.704692580435663;
    h0[0][11] = t13 * 0.3905423055996471;
    h0[1][0] = 0.0;
    h0[1][1] = 0.0;
    h0[1][2] = t211
        + (t301
            + (t370
                + (theta1_dot * (t369 - t371)
                    + (theta0_dot * (t369 - (s0 * 14.9) - t371) - t305 - t215)))) - t111;
    h0[1][3] = t3 * (t304 - t371) + (t211 + (t301 + (t370 - t305 - t215)) - t111);
    h0[1][4] = t4 * t304 + (t211 + (t301 - t305 - t215) - t111);
    h0[1][5] = t8 * t214 + (t211 - t215 - t111);
    h0[1][6] = t11 * t115 - t111;
    h0[1][7] = 10.54047114613869 * t14;
    h0[1][8] = 1.9806958955456337 * (-(t8 * t9));
    h0[1][9] = 0.0;
    h0[1][10] = 0.704692580435663 * t17;
    h0[1][11] = 0.3905423055996471 * t17;
    h0[2][0] = 0.0;
    h0[2][1] = 0.0;
    h0[2][2] = t384 + (t314 + (t383 + (t399 + (t331 + (theta1_dot * t397)))));
    h0[2][3] = t3 * (t396 - t321 - t322) + (t384 + (t314 + (t383 + (t331 + t399))));
    h0[2][4] = t4 * (t385 - t386 - t320 - t321 - t322 - t387 - t323 - t324 - t325)
        + (t384 + (t314 + (t331 + t383)));
    h0[2][5] = t8
        * (t316 - t317 - t318 - t319 - t147 - t148 - t149 - t320 - t321 - t322 - t323
            - t324 - t325 - t326 - t327 + t328 - t152 - t329 - t154 - t330)
        + (t314 + t331);
    h0[2][6] = t11
        * (t146 - t147 - t148 - t149 - (0.704692580435663 * t139)
            - (0.3905423055996471 * t140) - t150 - t151 - t152 - t153 - t154 - t155)
        + (t136 + t137);
    h0[2][7] = t4 * (t24 - t25 - t26 + t27 + t28 + t29 + t30 + t31);
    h0[2][8] = t8 * t40;
    h0[2][9] = t42;
    h0[2][10] = t11 * t53;
    h0[2][11] = t11 * t59;
    h0[3][0] = 0.0;
    h0[3][1] = 0.0;
    h0[3][2] = t393 + (theta0_dot * (-t397));
    h0[3][3] = t393;
    h0[3][4] = t4 * t394 + (t392 + (t333 + (t335 + t391)));
    h0[3][5] = t8 * t334 + (t333 + t335);
    h0[3][6] = t11 * t158 + (t156 + t157);
    h0[3][7] = t4 * t60;
    h0[3][8] = t8 * t61;
    h0[3][9] = t42;
    h0[3][10] = t11 * t62;
    h0[3][11] = t11 * t63;
    h0[4][0] = 0.0;
    h0[4][1] = 0.0;
    h0[4][2] = theta1_dot * (-t389) + (t373 + (theta0_dot * (-t398)));
    h0[4][3] = t373 + (t3 * (-t394));
    h0[4][4] = t373;
    h0[4][5] = t8 * t338 + (t337 + t339);
    h0[4][6] = t11 * t161 + (t159 + t160);
    h0[4][7] = t4 * t64;
    h0[4][8] = t8 * t65;
    h0[4][9] = t42;
    h0[4][10] = t11 * t66;
    h0[4][11] = t11 * t67;
    h0[5][0] = 0.0;
    h0[5][1] = 0.0;
    h0[5][2] = t374 + (t395 + (theta1_dot * (-t390) + (t259 + (theta0_dot * (-t382)))));
    h0[5][3] = t3 * (-t334) + (t374 + (t259 + t395));
    h0[5][4] = t4 * (-t338) + (t259 + t374);
    h0[5][5] = t259;
    h0[5][6] = t11 * (-t118) + (t162 + t163);
    h0[5][7] = t4 * t68;
    h0[5][8] = t8 * t36;
    h0[5][9] = t42;
    h0[5][10] = t11 * t69;
    h0[5][11] = t11 * t70;
    h0[6][0] = 0.0;
    h0[6][1] = 0.0;
    h0[6][2] = t261
        + (t260 + (t340 + (theta1_dot * (-t332) + (t262 + (theta0_dot * (-t313))))));
    h0[6][3] = t3 * (-t158) + (t261 + (t260 + (t262 + t340)));
    h0[6][4] = t4 * (-t161) + (t261 + (t260 + t262));
    h0[6][5] = t71 + (t8 * t118);
    h0[6][6] = t71;
    h0[6][7] = t4 * t72;
    h0[6][8] = 0.0;
    h0[6][9] = 0.0;
    h0[6][10] = t11 * t48;
    h0[6][11] = t11 * t54;
    h0[7][0] = 0.0;
    h0[7][1] = 0.0;
    h0[7][2] = t218 + (t264 + (t342 + (theta1_dot * t376 + (theta0_dot * t375 - t219))))
        - t119;
    h0[7][3] = t3 * (-t60) + (t218 + (t264 + (t342 - t219)) - t119);
    h0[7][4] = t4 * (-t64) + (t218 + (t264 - t219) - t119);
    h0[7][5] = t8 * (-t68) + (t218 - t219 - t119);
    h0[7][6] = t11 * (-t72) - t119;
    h0[7][7] = 0.0;
    h0[7][8] = 3.9613917910912675 * (-(s3 * t8));
    h0[7][9] = 0.0;
    h0[7][10] = 1.409385160871326 * t74;
    h0[7][11] = 0.7810846111992942 * t74;
    h0[8][0] = 0.0;
    h0[8][1] = 0.0;
    h0[8][2] = t165 + (t220 + (theta1_dot * t221 + (theta0_dot * (-t40) - t166)));
    h0[8][3] = t3 * t221 + (t165 + (t220 - t166));
    h0[8][4] = t4 * t164 + (t165 - t166);
    h0[8][5] = 2.2 * (-(t8 * q31));
    h0[8][6] = 0.0;
    h0[8][7] = 3.9613917910912675 * (t4 * s3);
    h0[8][8] = 0.0;
    h0[8][9] = 0.0;
    h0[8][10] = 0.0;
    h0[8][11] = 0.0;
    h0[9][0] = 0.0;
    h0[9][1] = 0.0;
    h0[9][2] = t75;
    h0[9][3] = t75;
    h0[9][4] = t75;
    h0[9][5] = t75;
    h0[9][6] = 0.0;
    h0[9][7] = 0.0;
    h0[9][8] = 0.0;
    h0[9][9] = 0.0;
    h0[9][10] = 0.0;
    h0[9][11] = 0.0;
    h0[10][0] = 0.0;
    h0[10][1] = 0.0;
    h0[10][2] = t225
        + (t222 + (t265 + (theta1_dot * t266 + (theta0_dot * (-t53) - t121))));
    h0[10][3] = t3 * t266 + (t225 + (t222 + (t265 - t121)));
    h0[10][4] = t4 * t224 + (t222 - t121 + t225);
    h0[10][5] = t8 * t120 - t121;
    h0[10][6] = 0.9 * (-(t11 * q41));
    h0[10][7] = 1.409385160871326 * t76;
    h0[10][8] = 0.0;
    h0[10][9] = 0.0;
    h0[10][10] = 0.0;
    h0[10][11] = 0.0;
    h0[11][0] = 0.0;
    h0[11][1] = 0.0;
    h0[11][2] = t226 + (t267 + (theta1_dot * t268 + (t228 + (theta0_dot * (-t59)))));
    h0[11][3] = t3 * t268 + (t226 + (t228 + t267));
    h0[11][4] = t4 * t227 + (t226 + t228);
    h0[11][5] = t8 * t122 - t123;
    h0[11][6] = 0.9 * (-(t11 * q42));
    h0[11][7] = 0.7810846111992942 * t76;
    h0[11][8] = 0.0;
    h0[11][9] = 0.0;
    h0[11][10] = 0.0;
    h0[11][11] = 0.0;
    ch[0][0] = 0.0;
    ch[0][1] = 0.0;
    ch[0][2] = t168
        + (t271
            + (t344
                + (theta1_dot * (t343 - t1) + (theta0_dot * (t343 - c0 - t1) - t276))))
        - t127;
    ch[0][3] = t3 * (t275 - t1) + (t168 + (t271 + (t344 - t276)) - t127);
    ch[0][4] = t4 * t275 + (t168 + (t271 - t276) - t127);
    ch[0][5] = t8 * t170 + (t168 - t127);
    ch[0][6] = t11 * t126 - t127;
    ch[0][7] = t5 * 2.0;
    ch[0][8] = 0.0;
    ch[0][9] = 0.0;
    ch[0][10] = t13 * 2.0;
    ch[0][11] = t12 * 2.0;
    ch[1][0] = 0.0;
    ch[1][1] = 0.0;
    ch[1][2] = t172
        + (t279
            + (t346
                + (theta1_dot * (t345 - t0) + (theta0_dot * (t345 - s0 - t0) - t284))))
        - t129;
    ch[1][3] = t3 * (t283 - t0) + (t172 + (t279 + (t346 - t284)) - t129);
    ch[1][4] = t4 * t283 + (t172 + (t279 - t284) - t129);
    ch[1][5] = t8 * t174 + (t172 - t129);
    ch[1][6] = t11 * t128 - t129;
    ch[1][7] = t14 * 2.0;
    ch[1][8] = 0.0;
    ch[1][9] = 0.0;
    ch[1][10] = t17 * 2.0;
    ch[1][11] = t16 * 2.0;
    ch[2][0] = 0.0;
    ch[2][1] = 0.0;
    ch[2][2] = t350 + (t237 + (t348 + (t380 + (t190 + (theta1_dot * t377)))));
    ch[2][3] = t3 * (t175 - s1 - t353 - t238 - t176 - t355 - t180)
        + (t350 + (t237 + (t348 + (t190 + t380))));
    ch[2][4] = t4
        * (t182
            + (t175 - t353 - t354 - t238 - t239 - t176 - t177 - t355 - t180 - t356
                - t181)) + (t350 + (t237 + (t190 + t348)));
    ch[2][5] = t8
        * (t186
            + (t182 + (t175 - t238 - t239 - t240 - t176 - t177 - t178 - t180 - t181)
                + t241 + t242 - t184 - t243) + t244) + (t190 + t237);
    ch[2][6] = t11
        * (t175 - t176 - t177 - t178 - t179 - t180 - t181 + t182 + t183 - t184 - t185
            + t186 + t187 - t188 + t189) + t190;
    ch[2][7] = t4 * (t77 - t78 - t79 + t80 + t81 + (t22 * 4.0) - (t23 * 4.0));
    ch[2][8] = 0.0;
    ch[2][9] = 0.0;
    ch[2][10] = t11 * t89;
    ch[2][11] = t11 * t90;
    ch[3][0] = 0.0;
    ch[3][1] = 0.0;
    ch[3][2] = t362 + (theta0_dot * (-t377));
    ch[3][3] = t362;
    ch[3][4] = t4 * t363 + (t361 + (t246 + (t192 + t359)));
    ch[3][5] = t8 * t247 + (t192 + t246);
    ch[3][6] = t11 * t191 + t192;
    ch[3][7] = t4 * t93;
    ch[3][8] = 0.0;
    ch[3][9] = 0.0;
    ch[3][10] = t11 * t94;
    ch[3][11] = t11 * t95;
    ch[4][0] = 0.0;
    ch[4][1] = 0.0;
    ch[4][2] = theta1_dot * (-t357) + (t287 + (theta0_dot * (-t379)));
    ch[4][3] = t287 + (t3 * (-t363));
    ch[4][4] = t287;
    ch[4][5] = t8 * t251 + (t194 + t249);
    ch[4][6] = t11 * t193 + t194;
    ch[4][7] = t4 * t96;
    ch[4][8] = 0.0;
    ch[4][9] = 0.0;
    ch[4][10] = t11 * t97;
    ch[4][11] = t11 * t98;
    ch[5][0] = 0.0;
    ch[5][1] = 0.0;
    ch[5][2] = t288 + (t364 + (theta1_dot * (-t358) + (t197 + (theta0_dot * (-t347)))));
    ch[5][3] = t3 * (-t247) + (t288 + (t197 + t364));
    ch[5][4] = t4 * (-t251) + (t197 + t288);
    ch[5][5] = t197;
    ch[5][6] = t196 + (t11 * t198);
    ch[5][7] = t4 * t99;
    ch[5][8] = 0.0;
    ch[5][9] = 0.0;
    ch[5][10] = t11 * t100;
    ch[5][11] = t11 * t101;
    ch[6][0] = 0.0;
    ch[6][1] = 0.0;
    ch[6][2] = t290
        + (t289 + (t365 + (theta1_dot * (-t245) + (t132 + (theta0_dot * (-t236))))));
    ch[6][3] = t3 * (-t191) + (t290 + (t289 + (t132 + t365)));
    ch[6][4] = t4 * (-t193) + (t290 + (t132 + t289));
    ch[6][5] = t132 + (t8 * (-t198));
    ch[6][6] = t132;
    ch[6][7] = t4 * t102;
    ch[6][8] = 0.0;
    ch[6][9] = 0.0;
    ch[6][10] = t103;
    ch[6][11] = t104;
    ch[7][0] = 0.0;
    ch[7][1] = 0.0;
    ch[7][2] = t200 + (t253 + (t291 + (theta0_dot * (-t349) + (theta1_dot * (-t360)))))
        - t133;
    ch[7][3] = t3 * (-t93) + (t200 + (t253 + t291) - t133);
    ch[7][4] = t4 * (-t96) + (t200 + t253 - t133);
    ch[7][5] = t8 * (-t99) + (t200 - t133);
    ch[7][6] = t11 * (-t102) - t133;
    ch[7][7] = 0.0;
    ch[7][8] = 0.0;
    ch[7][9] = 0.0;
    ch[7][10] = t74 * 4.0;
    ch[7][11] = t73 * 4.0;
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
    ch[9][2] = 0.0;
    ch[9][3] = 0.0;
    ch[9][4] = 0.0;
    ch[9][5] = 0.0;
    ch[9][6] = 0.0;
    ch[9][7] = 0.0;
    ch[9][8] = 0.0;
    ch[9][9] = 0.0;
    ch[9][10] = 0.0;
    ch[9][11] = 0.0;
    ch[10][0] = 0.0;
    ch[10][1] = 0.0;
    ch[10][2] = t134
        + (t254 + (t292 + (theta1_dot * t95 + (t255 + (theta0_dot * t90)))));
    ch[10][3] = t3 * t95 + (t134 + (t254 + (t255 + t292)));
    ch[10][4] = t4 * t98 + (t134 + (t254 + t255));
    ch[10][5] = t8 * t101 + t134;
    ch[10][6] = t104;
    ch[10][7] = t76 * 4.0;
    ch[10][8] = 0.0;
    ch[10][9] = 0.0;
    ch[10][10] = 0.0;
    ch[10][11] = 0.0;
    ch[11][0] = 0.0;
    ch[11][1] = 0.0;
    ch[11][2] = t135 + (t256 + (t293 + (theta1_dot * t94 + (theta0_dot * t89 - t255))));
    ch[11][3] = t3 * t94 + (t135 + (t256 + (t293 - t255)));
    ch[11][4] = t4 * t97 + (t135 + (t256 - t255));
    ch[11][5] = t8 * t100 + t135;
    ch[11][6] = t103;
    ch[11][7] = 4.0 * (-t76);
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
    let q31 = zeta[8];
    let theta3_dot = zeta_dot[5];
    let t0 = theta3_dot * theta3_dot;
    let theta2_dot = zeta_dot[4];
    let s3 = trig.sin[3];
    let q21 = zeta[7];
    let c3 = trig.cos[3];
    let t1 = q21 * c3;
    let t2 = q31 * 2.2;
    let t3 = s3 * 2.7729742537638873 - t2 - (t1 * 3.9613917910912675);
    let q21_dot = zeta_dot[7];
    let t4 = s3 * q21_dot * 7.922783582182535;
    let theta1_dot = zeta_dot[3];
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t5 = c3 * s2 + (s3 * c2);
    let t6 = t3 + (t5 * 1.9806958955456337);
    let t7 = q31 * 4.4;
    let t8 = s3 * 5.545948507527775 - t7 - (t1 * 7.922783582182535);
    let t9 = theta2_dot * t8;
    let t10 = theta3_dot * t7;
    let theta0_dot = zeta_dot[2];
    let s1 = trig.sin[1];
    let c1 = trig.cos[1];
    let t11 = c2 * s1 + (s2 * c1);
    let t12 = c2 * c1 - (s2 * s1);
    let t13 = c3 * t11 + (s3 * t12);
    let t14 = t8 + (3.9613917910912675 * t5);
    let q32 = zeta[9];
    let t15 = theta3_dot * 4.4;
    let t16 = theta2_dot * 4.4;
    let theta4_dot = zeta_dot[6];
    let s0 = trig.sin[0];
    let c0 = trig.cos[0];
    let t17 = c1 * s0 + (s1 * c0);
    let t18 = c1 * c0 - (s1 * s0);
    let t19 = c2 * t17 + (s2 * t18);
    let t20 = c2 * t18 - (s2 * t17);
    let t21 = c3 * t19 + (s3 * t20);
    let t22 = c3 * t20 - (s3 * t19);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t23 = t22 * c4 - (t21 * s4);
    let q41_dot = zeta_dot[10];
    let q42_dot = zeta_dot[11];
    let t24 = q41_dot * 1.409385160871326 + (q42_dot * 0.7810846111992942);
    let t25 = t23 * t24;
    let t26 = t21 * c4 + (t22 * s4);
    let q41 = zeta[10];
    let q42 = zeta[11];
    let t27 = q41 * 0.704692580435663 + (q42 * 0.3905423055996471);
    let t28 = t23 * 0.405 - (t26 * t27);
    let q31_dot = zeta_dot[8];
    let t29 = 1.409385160871326 * q41 + (0.7810846111992942 * q42);
    let t30 = t23 * 0.81 - (t26 * t29);
    let t31 = theta4_dot * t30;
    let t32 = q31 * t21;
    let t33 = 2.2 * t22;
    let t34 = t28 + t33 - (1.9806958955456337 * t32);
    let t35 = 3.9613917910912675 * (t22 * q31_dot);
    let t36 = q21_dot * t20;
    let t37 = t30 + (4.4 * t22) - (3.9613917910912675 * t32);
    let t38 = q21 * t19;
    let t39 = t34 + (t20 * 7.909999999999999) - (t38 * 10.54047114613869);
    let t40 = theta3_dot * t37 + (t31 + (t25 + (t35 + (t36 * 21.08094229227738))));
    let t41 = t37 + (t20 * 15.819999999999999) - (t38 * 21.08094229227738);
    let t42 = t39 + (t18 * 10.9);
    let t43 = t40 + (theta2_dot * t41);
    let t44 = t24 * t26;
    let t45 = t23 * t27 + (t26 * 0.405);
    let t46 = t23 * t29 + (t26 * 0.81);
    let t47 = theta4_dot * t46;
    let t48 = q31 * t22;
    let t49 = 2.2 * t21;
    let t50 = t45 + t49 + (1.9806958955456337 * t48);
    let t51 = 3.9613917910912675 * (t21 * q31_dot);
    let t52 = q21_dot * t19;
    let t53 = t46 + (4.4 * t21) + (3.9613917910912675 * t48);
    let t54 = q21 * t20;
    let t55 = t50 + (t19 * 7.909999999999999) + (10.54047114613869 * t54);
    let t56 = theta3_dot * t53 + (t47 + (t44 + (t51 + (21.08094229227738 * t52))));
    let t57 = t53 + (t19 * 15.819999999999999) + (21.08094229227738 * t54);
    let t58 = t55 + (t17 * 10.9);
    let t59 = t56 + (theta2_dot * t57);
    let q32_dot = zeta_dot[9];
    let t60 = q32 * q32_dot;
    let t61 = -t14;
    let t62 = q31_dot * (t61 - (3.9613917910912675 * t13));
    let t63 = c3 * t12 - (s3 * t11);
    let t64 = t13 * c4 + (s4 * t63);
    let t65 = c3 * c2 - (s3 * s2);
    let t66 = t5 * c4 + (s4 * t65);
    let t67 = s3 * c4 + (c3 * s4);
    let t68 = c3 * c4 - (s3 * s4);
    let t69 = q21 * t68;
    let t70 = q42 * 1.8;
    let t71 = 0.7810846111992942 * t66;
    let t72 = t67 * 1.0935184556790118;
    let t73 = s4 * 0.8591930723192237;
    let t74 = t69 * 1.5621692223985884;
    let t75 = q42_dot * (t70 - (0.7810846111992942 * t64) - t71 - t72 - t73 + t74);
    let t76 = q41 * 1.8;
    let t77 = 1.409385160871326 * t66;
    let t78 = t67 * 1.973139225219856;
    let t79 = s4 * 1.5503236769584587;
    let t80 = t69 * 2.818770321742652;
    let t81 = q41_dot * (t76 - (1.409385160871326 * t64) - t77 - t78 - t79 + t80);
    let t82 = q31 * c3;
    let t83 = q41 * 2.818770321742652 + (q42 * 1.5621692223985884);
    let t84 = t68 * t83;
    let t85 = q21 * 38.2;
    let t86 = s2 * 21.08094229227738;
    let t87 = s3 * 8.8;
    let t88 = t67 * 1.62;
    let t89 = 7.922783582182535 * t82;
    let t90 = 4.4 * t60;
    let t91 = q21_dot * (t84 + (t85 - (t11 * 21.08094229227738) - t86 + t87 + t88 + t89))
        + (t81 + (t75 + (t62 + t90)));
    let t92 = c4 * t63 - (t13 * s4);
    let t93 = t27 * t92;
    let t94 = c4 * t65 - (t5 * s4);
    let t95 = t27 * t94;
    let t96 = t67 * (q21 * t29 + 0.567);
    let t97 = t68
        * (q21 * 0.81 - (q41 * 0.986569612609928) - (q42 * 0.5467592278395059));
    let t98 = c4 * (q41 * 0.7751618384792294 + (q42 * 0.42959653615961185));
    let t99 = 0.405 * t64;
    let t100 = 0.405 * t66;
    let t101 = s4 * 0.44550000000000006;
    let t102 = t98 + (t96 + (t95 + (t93 + (t99 + t100 + t101))) - t97);
    let t103 = t29 * t92;
    let t104 = t29 * t94;
    let t105 = t67 * (q21 * t83 + 1.134);
    let t106 = t68
        * (q21 * 1.62 - (q41 * 1.973139225219856) - (q42 * 1.0935184556790118));
    let t107 = c4 * (q41 * 1.5503236769584587 + (q42 * 0.8591930723192237));
    let t108 = 0.81 * t64;
    let t109 = 0.81 * t66;
    let t110 = s4 * 0.8910000000000001;
    let t111 = t107 + (t105 + (t104 + (t103 + (t108 + t109 + t110))) - t106);
    let t112 = theta4_dot * t111;
    let t113 = q21 * t12;
    let t114 = q31 * t63;
    let t115 = t11 * 7.909999999999999;
    let t116 = 2.2 * t13;
    let t117 = t93
        + (t99 + (s1 * 10.9 + t115 + t116) + (10.54047114613869 * t113)
            + (1.9806958955456337 * t114));
    let t118 = t11 * 15.819999999999999;
    let t119 = 4.4 * t13;
    let t120 = t112 - t91;
    let t121 = q31 * (t63 + t65);
    let t122 = q21 * (c2 + t12);
    let t123 = s2 * 7.909999999999999;
    let t124 = 2.2 * t5;
    let t125 = 1.9806958955456337 * t121;
    let t126 = t95
        + (t93 + (t100 + (t99 + (t116 + (t115 + t123) + t124))) + t125
            + (10.54047114613869 * t122));
    let t127 = s2 * 15.819999999999999;
    let t128 = 4.4 * t5;
    let t129 = 3.9613917910912675 * t121;
    let t130 = t104
        + (t103 + (t109 + (t108 + (t119 + (t118 + t127) + t128))) + t129
            + (21.08094229227738 * t122));
    let t131 = q31 * q21;
    let t132 = s3 * (3.08 + (3.9613917910912675 * t131));
    let t133 = q21 * 4.4;
    let t134 = c3 * (t133 - (q31 * 2.7729742537638873));
    let t135 = t116 + t124;
    let t136 = t96 + (t132 + (t95 + (t125 + (t93 + (t100 + (t99 + t135))))) - t134)
        - t97;
    let t137 = s3 * (6.16 + (7.922783582182535 * t131));
    let t138 = c3 * (q21 * 8.8 - (q31 * 5.545948507527775));
    let t139 = t105
        + (t137 + (t104 + (t129 + (t103 + (t109 + (t108 + (t119 + t128)))))) - t138)
        - t106;
    let t140 = q31_dot * t61;
    let t141 = t74 + (t70 - t71 - t72 - t73);
    let t142 = q42_dot * t141;
    let t143 = t80 + (t76 - t77 - t78 - t79);
    let t144 = q41_dot * t143;
    let t145 = t84 + (t89 + (t88 + (t87 + (t85 - t86))));
    let t146 = q21_dot * t145 + (t144 + (t142 + (t90 + t140)));
    let t147 = q21 * c2;
    let t148 = q31 * t65;
    let t149 = 1.9806958955456337 * t148;
    let t150 = t95 + (t100 + (t123 + t124) + (10.54047114613869 * t147) + t149);
    let t151 = 3.9613917910912675 * t148;
    let t152 = t104 + (t109 + (t127 + t128) + (21.08094229227738 * t147) + t151);
    let t153 = theta1_dot * t152;
    let t154 = t98 + (t96 + (t95 + (t100 + t101)) - t97);
    let t155 = t107 + (t105 + (t104 + (t109 + t110)) - t106);
    let t156 = theta1_dot * t155;
    let t157 = t96 + (t132 + (t95 + (t149 + (t100 + t124))) - t134) - t97;
    let t158 = t105 + (t137 + (t104 + (t151 + (t109 + t128))) - t138) - t106;
    let t159 = theta1_dot * t158;
    let t160 = q31_dot * (-t8);
    let t161 = t74 + (t70 - t72 - t73);
    let t162 = q42_dot * t161;
    let t163 = t80 + (t76 - t78 - t79);
    let t164 = q41_dot * t163;
    let t165 = t84 + (t89 + (t88 + (t85 + t87)));
    let t166 = q21_dot * t165 + (t164 + (t162 + (t90 + t160)));
    let t167 = t98 + (t96 + t101 - t97);
    let t168 = t107 + (t105 + t110 - t106);
    let t169 = theta2_dot * t168;
    let t170 = theta4_dot * t168;
    let t171 = t96 + (t132 - t134) - t97;
    let t172 = t105 + (t137 - t138) - t106;
    let t173 = theta2_dot * t172;
    let t174 = t70 - t73;
    let t175 = q42_dot * t174;
    let t176 = t76 - t79;
    let t177 = q41_dot * t176;
    let t178 = t177 + (t175 + (4.4 * (t60 + (q31 * q31_dot))));
    let t179 = t98 + t101;
    let t180 = t107 + t110;
    let t181 = theta3_dot * t180;
    let t182 = theta4_dot * t180;
    let t183 = t84 + (t89 + (t87 + t88));
    let t184 = q21_dot * t183;
    let t185 = 1.8 * (q41_dot * q41 + (q42_dot * q42));
    let t186 = t84 + t88;
    let t187 = q21_dot * t186;
    let t188 = t67 * (q41_dot * 2.818770321742652 + (q42_dot * 1.5621692223985884));
    let t189 = t29 * t68 + (0.81 * t67);
    let t190 = theta4_dot * t186;
    let t191 = s3 * 4.4;
    let t192 = t189 + t191 + (3.9613917910912675 * t82);
    let t193 = 7.922783582182535 * (s3 * q31_dot);
    let t194 = t190 + (t188 + t193);
    let t195 = theta3_dot * t183;
    let t196 = t192 + (q21 * 19.1);
    let t197 = s2 * 10.54047114613869 - t196;
    let t198 = theta2_dot * t165;
    let t199 = theta4_dot * theta4_dot;
    let t200 = q41 * 0.9;
    let t201 = s4 * 0.7751618384792294 - t200;
    let t202 = theta4_dot * t76;
    let t203 = t201 + (t67 * 0.986569612609928) - (1.409385160871326 * t69);
    let t204 = q21_dot * t67;
    let t205 = theta3_dot * (-t176);
    let t206 = 2.818770321742652 * t204;
    let t207 = t203 + (0.704692580435663 * t66);
    let t208 = theta2_dot * (-t163);
    let t209 = q42 * 0.9;
    let t210 = s4 * 0.42959653615961185 - t209;
    let t211 = theta4_dot * t70;
    let t212 = t210 + (t67 * 0.5467592278395059) - (0.7810846111992942 * t69);
    let t213 = theta3_dot * (-t174);
    let t214 = 1.5621692223985884 * t204 - t211;
    let t215 = t212 + (0.3905423055996471 * t66);
    let t216 = theta2_dot * (-t161);
    let t217 = q41_dot - q42_dot;
    let t218 = t23 * t217;
    let t219 = q41 - q42;
    let t220 = t26 * t219;
    let t221 = t23 * 0.9 - (t220 * 2.0);
    let t222 = t218 * 4.0;
    let t223 = t23 * 1.8 - (t220 * 4.0);
    let t224 = theta4_dot * t223;
    let t225 = t221 + (t22 * 1.1);
    let t226 = t33 + t223;
    let t227 = t225 + (t20 * 1.4) - (t38 * 2.0);
    let t228 = theta3_dot * t226 + (t224 + (4.0 * (t36 + t218)));
    let t229 = t226 + (t20 * 2.8) - (t38 * 4.0);
    let t230 = t18 + t227;
    let t231 = t228 + (theta2_dot * t229);
    let t232 = t26 * t217;
    let t233 = t23 * t219;
    let t234 = t26 * 0.9 + (2.0 * t233);
    let t235 = 4.0 * t232;
    let t236 = t26 * 1.8 + (4.0 * t233);
    let t237 = theta4_dot * t236;
    let t238 = t234 + (t21 * 1.1);
    let t239 = t49 + t236;
    let t240 = t238 + (t19 * 1.4) + (t54 * 2.0);
    let t241 = theta3_dot * t239 + (t237 + (4.0 * (t52 + t232)));
    let t242 = t239 + (t19 * 2.8) + (t54 * 4.0);
    let t243 = t17 + t240;
    let t244 = t241 + (theta2_dot * t242);
    let t245 = q42 * 8.0 - (q41 * 8.0);
    let t246 = t66 * 4.0;
    let t247 = t67 * 5.6;
    let t248 = 4.4 * s4;
    let t249 = t245 + (t64 * 4.0) + t246 + t247 + t248 - (t69 * 8.0);
    let t250 = q42_dot * t249;
    let t251 = q41_dot * (-t249);
    let t252 = t68 * t219;
    let t253 = q21 * 8.0;
    let t254 = s2 * 4.0;
    let t255 = t67 * 3.6;
    let t256 = 8.0 * t252;
    let t257 = q21_dot * (t191 + (t253 - (t11 * 4.0) - t254) + t255 + t256)
        + (t250 + t251);
    let t258 = t92 * t219;
    let t259 = t11 * 1.4;
    let t260 = t13 * 1.1;
    let t261 = t64 * 0.9;
    let t262 = 2.0 * t258;
    let t263 = s1 + t259 + t260 + t261 + (t113 * 2.0) + t262;
    let t264 = t11 * 2.8;
    let t265 = t64 * 1.8;
    let t266 = 4.0 * t258;
    let t267 = t94 * t219;
    let t268 = s2 * 1.4;
    let t269 = t5 * 1.1;
    let t270 = t66 * 0.9;
    let t271 = 2.0 * t267;
    let t272 = t262 + (t261 + (t260 + (t259 + t268) + t269) + t270 + (t122 * 2.0))
        + t271;
    let t273 = s2 * 2.8;
    let t274 = t66 * 1.8;
    let t275 = 4.0 * t267;
    let t276 = t266 + (t265 + (t124 + (t116 + (t264 + t273))) + t274 + (t122 * 4.0))
        + t275;
    let t277 = t67 * (1.26 + (4.0 * (q21 * t219)));
    let t278 = t68 * (q21 * 1.8 - (q41 * 2.8) + (q42 * 2.8));
    let t279 = c4 * t219;
    let t280 = s4 * 0.9900000000000001;
    let t281 = 2.2 * t279;
    let t282 = t277 + (t271 + (t262 + (t261 + t270 + t280))) - t278 + t281;
    let t283 = t67 * (2.52 + (t219 * t253));
    let t284 = t68 * (q21 * 3.6 - (q41 * 5.6) + (q42 * 5.6));
    let t285 = s4 * 1.9800000000000002;
    let t286 = 4.4 * t279;
    let t287 = t283 + (t275 + (t266 + (t265 + t274 + t285))) - t284 + t286;
    let t288 = s3 * 1.54;
    let t289 = t1 * 2.2;
    let t290 = t277 + (t271 + (t262 + (t270 + (t261 + (t260 + t269 + t288)) - t289)))
        - t278;
    let t291 = s3 * 3.08;
    let t292 = c3 * t133;
    let t293 = t283 + (t275 + (t266 + (t274 + (t265 + (t135 + t291)) - t292))) - t284;
    let t294 = t68 * t253;
    let t295 = t248 + (t247 + (t245 + t246)) - t294;
    let t296 = q42_dot * t295;
    let t297 = q41_dot * (-t295);
    let t298 = t256 + (t255 + (t191 + (t253 - t254)));
    let t299 = q21_dot * t298 + (t296 + t297);
    let t300 = t271 + (t270 + (t268 + t269) + (t147 * 2.0));
    let t301 = t275 + (t274 + (t124 + t273) + (t147 * 4.0));
    let t302 = theta1_dot * t301;
    let t303 = t281 + (t277 + (t271 + (t270 + t280)) - t278);
    let t304 = t286 + (t283 + (t275 + (t274 + t285)) - t284);
    let t305 = theta1_dot * t304;
    let t306 = t277 + (t271 + (t270 + (t269 + t288) - t289)) - t278;
    let t307 = t283 + (t275 + (t274 + (t124 + t291) - t292)) - t284;
    let t308 = theta1_dot * t307;
    let t309 = t248 + (t245 + t247) - t294;
    let t310 = q42_dot * t309;
    let t311 = q41_dot * (-t309);
    let t312 = t256 + (t255 + (t191 + t253));
    let t313 = q21_dot * t312 + (t310 + t311);
    let t314 = t277 + (t288 - t289) - t278;
    let t315 = t283 + (t291 - t292) - t284;
    let t316 = theta2_dot * t315;
    let t317 = t281 + (t277 + t280 - t278);
    let t318 = t286 + (t283 + t285 - t284);
    let t319 = theta2_dot * t318;
    let t320 = t245 + t248;
    let t321 = q42_dot * t320 + (q41_dot * (-t320));
    let t322 = t280 + t281;
    let t323 = t285 + t286;
    let t324 = theta3_dot * t323;
    let t325 = theta4_dot * t323;
    let t326 = t256 + (t191 + t255);
    let t327 = q21_dot * t326;
    let t328 = 8.0 * (q41_dot * t219 + (q42_dot * (-t219)));
    let t329 = t255 + t256;
    let t330 = q21_dot * t329;
    let t331 = t67 * 1.8 + (4.0 * t252);
    let t332 = 8.0 * (t67 * t217);
    let t333 = theta4_dot * t329;
    let t334 = t331 + (s3 * 2.2);
    let t335 = t332 + t333;
    let t336 = theta3_dot * t326;
    let t337 = q21 * 4.0;
    let t338 = t334 + t337;
    let t339 = s2 * 2.0 - t338;
    let t340 = theta2_dot * t312;
    let t341 = t199 * t219;
    let t342 = q42 * 4.0 - (q41 * 4.0) + (2.2 * s4);
    let t343 = theta4_dot * t219;
    let t344 = theta3_dot * (theta3_dot * t342 + (8.0 * (-t343)));
    let t345 = t342 + (t67 * 2.8) - (t68 * t337);
    let t346 = theta3_dot * t320;
    let t347 = 8.0 * (t204 - t343);
    let t348 = theta2_dot * (t346 + (theta2_dot * t345 + t347));
    let t349 = t345 + (t66 * 2.0);
    let t350 = theta2_dot * t309;
    let t351 = theta1_dot * (t350 + (t346 + (t347 + (theta1_dot * t349))));
    let t352 = theta0_dot
        * (theta1_dot * t295
            + (t350 + (t346 + (t347 + (theta0_dot * (t349 + (t64 * 2.0)))))));
    h0v[0] = (-(theta4_dot * (t25 + (theta4_dot * t28))))
        - (theta3_dot * (theta3_dot * t34 + (t31 + (t25 + t35))))
        - (theta2_dot * (theta2_dot * t39 + t40))
        - (theta1_dot * (theta1_dot * t42 + t43))
        - (theta0_dot
            * (theta0_dot * (t42 + (c0 * 14.9))
                + (t43 + (theta1_dot * (t41 + (t18 * 21.8))))));
    h0v[1] = (-(theta4_dot * (t44 + (theta4_dot * t45))))
        - (theta3_dot * (theta3_dot * t50 + (t47 + (t44 + t51))))
        - (theta2_dot * (theta2_dot * t55 + t56))
        - (theta1_dot * (theta1_dot * t58 + t59))
        - (theta0_dot
            * (theta0_dot * (t58 + (s0 * 14.9))
                + (t59 + (theta1_dot * (t57 + (t17 * 21.8))))));
    h0v[2] = theta0_dot * t91
        - (theta4_dot * (theta0_dot * t111 + (theta4_dot * t102 - t75 - t81)))
        - (theta1_dot
            * (theta0_dot
                * (t103
                    + (t108 + (s1 * 21.8 + t118 + t119) + (21.08094229227738 * t113)
                        + (3.9613917910912675 * t114))) + (theta1_dot * t117 + t120)))
        - (theta2_dot
            * (theta0_dot * t130 + (theta1_dot * t130 + (t120 + (theta2_dot * t126)))))
        - (theta3_dot
            * (theta0_dot * t139
                + (theta1_dot * t139
                    + (theta2_dot * t139
                        + (theta3_dot * t136 + (t112 - t90 - t62 - t75 - t81))))));
    h0v[3] = theta1_dot * t146 + (theta0_dot * (t146 + (theta0_dot * t117)))
        - (theta2_dot * (theta0_dot * t152 + (t153 + (theta2_dot * t150 - t146))))
        - (theta4_dot
            * (theta0_dot * t155
                + (t156 + (theta2_dot * t155 + (theta4_dot * t154 - t142 - t144)))))
        - (theta3_dot
            * (theta0_dot * t158
                + (t159
                    + (theta2_dot * t158
                        + (theta3_dot * t157
                            + (theta4_dot * t155 - t90 - t140 - t142 - t144))))));
    h0v[4] = theta0_dot * (t153 + (t166 + (theta0_dot * t126)) - t170)
        + (theta2_dot * t166 + (theta1_dot * (t166 + (theta1_dot * t150)))
            - (theta4_dot
                * (theta1_dot * t168 + (t169 + (theta4_dot * t167 - t162 - t164)))))
        - (theta3_dot
            * (theta0_dot * t172
                + (theta1_dot * t172
                    + (t173
                        + (theta3_dot * t171 + (t170 - t90 - t160 - t162 - t164))))));
    h0v[5] = theta0_dot * (t184 + (t173 + (t159 + (t178 + (theta0_dot * t136))) - t182))
        + (theta1_dot * (t184 + (t173 + (t178 + (theta1_dot * t157)) - t182))
            + (theta2_dot * (t184 + (t178 + (theta2_dot * t171) - t182))
                + (theta3_dot * t178
                    - (theta4_dot * (t181 + (theta4_dot * t179 - t175 - t177))))));
    h0v[6] = theta0_dot
        * (t187 + (t181 + (t169 + (t156 + (t185 + (theta0_dot * t102))))))
        + (theta1_dot * (t187 + (t181 + (t169 + (t185 + (theta1_dot * t154)))))
            + (theta2_dot * (t187 + (t181 + (t185 + (theta2_dot * t167))))
                + (theta3_dot * (theta3_dot * t179 + t185) + (theta4_dot * t185))));
    h0v[7] = (-(theta4_dot * (t188 + (theta4_dot * t189))))
        - (theta3_dot * (theta3_dot * t192 + t194))
        - (theta2_dot * (theta2_dot * t196 + (t194 + t195)))
        - (theta1_dot * (t198 + (t195 + (t190 + (t188 + (t193 - (theta1_dot * t197)))))))
        - (theta0_dot
            * (t198
                + (t195
                    + (t190
                        + (t188
                            + (t193
                                - (theta0_dot * (t197 + (t11 * 10.54047114613869)))))))
                - (theta1_dot * (-t145))));
    h0v[8] = theta0_dot
        * (theta1_dot * t14
            + (t9 + (t4 + (theta0_dot * (t6 + (1.9806958955456337 * t13)) - t10))))
        + (theta1_dot * (t9 + (t4 + (theta1_dot * t6 - t10)))
            + (theta2_dot * (theta2_dot * t3 - (q31 * theta3_dot * 4.4) + t4)
                - (t0 * t2)));
    h0v[9] = t0 * q32 * -2.2 - (theta2_dot * q32 * (theta2_dot * 2.2 + t15))
        - (theta1_dot * q32 * (t15 + (2.2 * theta1_dot + t16)))
        - (theta0_dot * q32 * (t15 + (t16 + (2.2 * theta0_dot + (4.4 * theta1_dot)))));
    h0v[10] = theta0_dot
        * (theta1_dot * (-t143)
            + (t208
                + (t205
                    + (t206
                        + (theta0_dot * (t207 + (0.704692580435663 * t64)) - t202)))))
        + (theta1_dot * (t208 + (t205 + (t206 + (theta1_dot * t207 - t202))))
            + (theta2_dot * (t205 + (theta2_dot * t203 - t202 + t206))
                + (theta3_dot * (theta3_dot * t201 - t202) - (t199 * t200))));
    h0v[11] = theta0_dot
        * (theta1_dot * (-t141)
            + (t216
                + (t213 + (t214 + (theta0_dot * (t215 + (0.3905423055996471 * t64)))))))
        + (theta1_dot * (t216 + (t213 + (t214 + (theta1_dot * t215))))
            + (theta2_dot * (t213 + (theta2_dot * t212 + t214))
                + (theta3_dot * (theta3_dot * t210 - t211) - (t199 * t209))));
    chv[0] = (-(theta4_dot * (theta4_dot * t221 + t222)))
        - (theta3_dot * (theta3_dot * t225 + (t222 + t224)))
        - (theta2_dot * (theta2_dot * t227 + t228))
        - (theta1_dot * (theta1_dot * t230 + t231))
        - (theta0_dot
            * (theta0_dot * (c0 + t230) + (t231 + (theta1_dot * (t229 + (t18 * 2.0))))));
    chv[1] = (-(theta4_dot * (theta4_dot * t234 + t235)))
        - (theta3_dot * (theta3_dot * t238 + (t235 + t237)))
        - (theta2_dot * (theta2_dot * t240 + t241))
        - (theta1_dot * (theta1_dot * t243 + t244))
        - (theta0_dot
            * (theta0_dot * (s0 + t243) + (t244 + (theta1_dot * (t242 + (t17 * 2.0))))));
    chv[2] = theta0_dot * t257
        - (theta1_dot
            * (theta0_dot * (t116 + (s1 * 2.0 + t264) + t265 + (t113 * 4.0) + t266)
                + (theta1_dot * t263 - t257)))
        - (theta2_dot
            * (theta0_dot * t276 + (theta1_dot * t276 + (theta2_dot * t272 - t257))))
        - (theta4_dot
            * (theta0_dot * t287
                + (theta1_dot * t287
                    + (theta2_dot * t287 + (theta4_dot * t282 - t250 - t251)))))
        - (theta3_dot
            * (theta0_dot * t293
                + (theta1_dot * t293
                    + (theta2_dot * t293
                        + (theta3_dot * t290 + (theta4_dot * t287 - t250 - t251))))));
    chv[3] = theta1_dot * t299 + (theta0_dot * (t299 + (theta0_dot * t263)))
        - (theta2_dot * (theta0_dot * t301 + (t302 + (theta2_dot * t300 - t299))))
        - (theta4_dot
            * (theta0_dot * t304
                + (t305 + (theta2_dot * t304 + (theta4_dot * t303 - t296 - t297)))))
        - (theta3_dot
            * (theta0_dot * t307
                + (t308
                    + (theta2_dot * t307
                        + (theta3_dot * t306 + (theta4_dot * t304 - t296 - t297))))));
    chv[4] = theta0_dot * (t302 + (t313 + (theta0_dot * t272)))
        + (theta2_dot * t313 + (theta1_dot * (t313 + (theta1_dot * t300))))
        - (theta3_dot
            * (theta0_dot * t315
                + (theta1_dot * t315 + (t316 + (theta3_dot * t314 - t310 - t311)))))
        - (theta4_dot
            * (theta0_dot * t318
                + (theta1_dot * t318
                    + (t319
                        + (theta3_dot * t318 + (theta4_dot * t317 - t310 - t311))))));
    chv[5] = theta0_dot * (t327 + (t316 + (t308 + (t321 + (theta0_dot * t290))) - t325))
        + (theta1_dot * (t327 + (t316 + (t321 + (theta1_dot * t306)) - t325))
            + (theta2_dot * (t327 + (t321 + (theta2_dot * t314) - t325))
                + (theta3_dot * t321
                    - (theta4_dot * (t324 + (theta4_dot * t322 - t321))))));
    chv[6] = theta0_dot
        * (t330 + (t328 + (t324 + (t319 + (t305 + (theta0_dot * t282))))))
        + (theta1_dot * (t330 + (t328 + (t324 + (t319 + (theta1_dot * t303)))))
            + (theta2_dot * (t330 + (t328 + (t324 + (theta2_dot * t317))))
                + (theta3_dot * (theta3_dot * t322 + t328) + (theta4_dot * t328))));
    chv[7] = (-(theta4_dot * (theta4_dot * t331 + t332)))
        - (theta3_dot * (theta3_dot * t334 + t335))
        - (theta2_dot * (theta2_dot * t338 + (t335 + t336)))
        - (theta1_dot * (t340 + (t336 + (t333 + (t332 - (theta1_dot * t339))))))
        - (theta0_dot
            * (t340 + (t336 + (t333 + (t332 - (theta0_dot * (t339 + (t11 * 2.0))))))
                - (theta1_dot * (-t298))));
    chv[8] = 0.0;
    chv[9] = 0.0;
    chv[10] = t352 + (t351 + (t348 + (t344 + (4.0 * (-t341)))));
    chv[11] = 4.0 * t341 - t344 - t348 - t351 - t352;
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
    let t0 = s0 * c1 + (c0 * s1);
    let t1 = c0 * c1 - (s0 * s1);
    let s2 = trig.sin[2];
    let c2 = trig.cos[2];
    let t2 = t1 * c2 - (t0 * s2);
    let t3 = t2 * -10.54047114613869;
    let t4 = t0 * c2 + (t1 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t5 = t2 * c3 - (t4 * s3);
    let t6 = t5 * -1.9806958955456337;
    let t7 = t4 * c3 + (t2 * s3);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t8 = t5 * c4 - (t7 * s4);
    let t9 = t8 * -0.704692580435663;
    let t10 = t8 * -0.3905423055996471;
    let t11 = -10.54047114613869 * t4;
    let t12 = -1.9806958955456337 * t7;
    let t13 = t7 * c4 + (t5 * s4);
    let t14 = -0.704692580435663 * t13;
    let t15 = -0.3905423055996471 * t13;
    let t16 = s1 * c2 + (c1 * s2);
    let t17 = -10.54047114613869 * t16;
    let t18 = c1 * c2 - (s1 * s2);
    let t19 = c3 * t16 + (s3 * t18);
    let t20 = -1.9806958955456337 * t19;
    let t21 = c3 * t18 - (s3 * t16);
    let t22 = c4 * t19 + (s4 * t21);
    let t23 = -0.704692580435663 * t22;
    let t24 = -0.3905423055996471 * t22;
    let t25 = (-t16) - s2;
    let t26 = t25 * 10.54047114613869;
    let t27 = s2 * c3 + (c2 * s3);
    let t28 = ((-t19) - t27) * 1.9806958955456337;
    let t29 = c2 * c3 - (s2 * s3);
    let t30 = c4 * t27 + (s4 * t29);
    let t31 = (-t22) - t30;
    let t32 = t31 * 0.704692580435663;
    let t33 = t31 * 0.3905423055996471;
    let t34 = s2 * -10.54047114613869;
    let t35 = -1.9806958955456337 * t27;
    let t36 = -0.704692580435663 * t30;
    let t37 = -0.3905423055996471 * t30;
    let t38 = s3 * -3.9613917910912675;
    let t39 = s3 * c4 + (c3 * s4);
    let t40 = t39 * -1.409385160871326;
    let t41 = t39 * -0.7810846111992942;
    let t42 = s4 * -0.7751618384792294;
    let t43 = s4 * -0.42959653615961185;
    let t44 = s3 * 3.9613917910912675;
    let t45 = t39 * 1.409385160871326;
    let t46 = t39 * 0.7810846111992942;
    let q31 = zeta[8];
    let t47 = q31 * 4.4;
    let q32 = zeta[9];
    let t48 = 4.4 * q32;
    let q41 = zeta[10];
    let t49 = q41 * 1.8;
    let q42 = zeta[11];
    let t50 = 1.8 * q42;
    let t51 = t2 * -2.0;
    let t52 = t8 * -2.0;
    let t53 = t8 * 2.0;
    let t54 = t4 * -2.0;
    let t55 = t13 * -2.0;
    let t56 = t13 * 2.0;
    let t57 = t16 * -2.0;
    let t58 = t22 * -2.0;
    let t59 = t22 * 2.0;
    let t60 = t25 * 2.0;
    let t61 = t31 * 2.0;
    let t62 = 2.0 * (-t31);
    let t63 = s2 * -2.0;
    let t64 = t30 * -2.0;
    let t65 = t30 * 2.0;
    let t66 = t39 * -4.0;
    let t67 = t39 * 4.0;
    let t68 = s4 * -2.2;
    let t69 = s4 * 2.2;
    let t70 = q41 - q42;
    let t71 = t70 * 8.0;
    let t72 = 0.704692580435663 * q41 + (0.3905423055996471 * q42);
    let t73 = t13 * t72 - (t8 * 0.405);
    let t74 = t13 * -0.405 - (t8 * t72);
    let t75 = c4 * t21 - (s4 * t19);
    let t76 = t72 * t75;
    let t77 = t22 * -0.405 - t76;
    let t78 = c4 * t29 - (s4 * t27);
    let t79 = t72 * t78;
    let t80 = t30 * -0.405 - t79;
    let q21 = zeta[7];
    let t81 = 1.409385160871326 * q41 + (0.7810846111992942 * q42);
    let t82 = t39 * (q21 * t81 + 0.567);
    let t83 = c3 * c4 - (s3 * s4);
    let t84 = t83
        * (q21 * 0.81 - (q41 * 0.986569612609928) - (q42 * 0.5467592278395059));
    let t85 = t84 - t82;
    let t86 = c3 * q21;
    let t87 = 3.9613917910912675 * t86 - (s3 * 2.7729742537638873);
    let t88 = q21 * t83;
    let t89 = 1.409385160871326 * t88 - (t39 * 0.986569612609928);
    let t90 = 0.7810846111992942 * t88 - (t39 * 0.5467592278395059);
    let t91 = t39 * -0.81 - (t81 * t83);
    let t92 = c4 * (q41 * 1.5503236769584587 + (q42 * 0.8591930723192237));
    let t93 = s4 * -0.8910000000000001 - t92;
    let t94 = c4 * (q41 * 0.7751618384792294 + (q42 * 0.42959653615961185));
    let t95 = s4 * -0.44550000000000006 - t94;
    let t96 = -t91;
    let t97 = s4 * 1.5503236769584587;
    let t98 = t49 - t97;
    let t99 = s4 * 0.7751618384792294;
    let t100 = t49 - t99;
    let t101 = s4 * 0.8591930723192237;
    let t102 = t50 - t101;
    let t103 = s4 * 0.42959653615961185;
    let t104 = t50 - t103;
    let t105 = t56 * t70 - (t8 * 0.9);
    let t106 = t13 * -0.9 - (t53 * t70);
    let t107 = t70 * t75;
    let t108 = 2.0 * t107;
    let t109 = t22 * -0.9 - t108;
    let t110 = t70 * t78;
    let t111 = 2.0 * t110;
    let t112 = t30 * -0.9 - t111;
    let t113 = t39 * (1.26 + (4.0 * (t70 * q21)));
    let t114 = t83 * (1.8 * q21 - (q41 * 2.8) + (q42 * 2.8));
    let t115 = t114 - t113;
    let t116 = 4.0 * t88;
    let t117 = t39 * 2.8;
    let t118 = t116 - t117;
    let t119 = -t118;
    let t120 = t39 * -1.8 - (4.0 * (t70 * t83));
    let t121 = c4 * t70;
    let t122 = 4.4 * t121;
    let t123 = s4 * -1.9800000000000002 - t122;
    let t124 = 2.2 * t121;
    let t125 = s4 * -0.9900000000000001 - t124;
    let t126 = -t120;
    let t127 = t31 * 0.405 - t76 - t79;
    let t128 = t27 * 1.9806958955456337;
    let t129 = t87 - t128;
    let t130 = t30 * 0.704692580435663;
    let t131 = t89 - t130;
    let t132 = t30 * 0.3905423055996471;
    let t133 = t90 - t132;
    let t134 = t89 - t99;
    let t135 = t90 - t103;
    let t136 = t47 - (s3 * 5.545948507527775) + (t86 * 7.922783582182535);
    let t137 = t47 + t87;
    let t138 = t105 - (t5 * 1.1);
    let t139 = t106 - (t7 * 1.1);
    let t140 = t19 * 1.1;
    let t141 = t109 - t140;
    let t142 = t31 * 0.9 - t108 - t111;
    let t143 = t27 * 1.1;
    let t144 = t112 - t143;
    let t145 = t120 - (s3 * 2.2);
    let t146 = t118 - t65;
    let t147 = -t146;
    let t148 = t118 - t69;
    let t149 = -t148;
    let t150 = -t145;
    let t151 = q41 * 8.0;
    let t152 = q42 * 8.0;
    let t153 = t151 - t152;
    let t154 = t153 - (s4 * 4.4);
    let t155 = t153 - t69;
    let t156 = -t155;
    let t157 = t73 - (t5 * 2.2) + (1.9806958955456337 * (t7 * q31));
    let t158 = t74 - (t7 * 2.2) - (1.9806958955456337 * (t5 * q31));
    let t159 = t21 * q31;
    let t160 = t19 * 2.2;
    let t161 = t77 - t160;
    let t162 = t161 - (1.9806958955456337 * t159);
    let t163 = t29 * q31;
    let t164 = t27 * 2.2;
    let t165 = t80 - t164 - (1.9806958955456337 * t163);
    let t166 = c3 * q31;
    let t167 = s3 * 4.4;
    let t168 = t91 - t167 - (3.9613917910912675 * t166);
    let t169 = t19 * 1.9806958955456337;
    let t170 = t129 - t169;
    let t171 = t22 * 0.704692580435663;
    let t172 = t131 - t171;
    let t173 = t22 * 0.3905423055996471;
    let t174 = t133 - t173;
    let t175 = t84 + (t80 - t82);
    let t176 = q31 * q21;
    let t177 = s3 * (6.16 + (7.922783582182535 * t176));
    let t178 = c3 * (q21 * 8.8 - (q31 * 5.545948507527775));
    let t179 = q41 * 2.818770321742652 + (q42 * 1.5621692223985884);
    let t180 = t39 * (q21 * t179 + 1.134);
    let t181 = t83
        * (q21 * 1.62 - (q41 * 1.973139225219856) - (q42 * 1.0935184556790118));
    let t182 = t181 + (t178 - t177 - t180);
    let t183 = s3 * (3.08 + (3.9613917910912675 * t176));
    let t184 = 4.4 * q21;
    let t185 = c3 * (t184 - (q31 * 2.7729742537638873));
    let t186 = t185 + (t85 - t183);
    let t187 = t131 - t99;
    let t188 = t133 - t103;
    let t189 = t181 + (t93 - t180);
    let t190 = s4 * 0.8910000000000001;
    let t191 = t85 - t190 - t92;
    let t192 = s4 * 0.44550000000000006;
    let t193 = t85 - t192 - t94;
    let t194 = -t168;
    let t195 = t136 - (t27 * 3.9613917910912675);
    let t196 = t136 - t128;
    let t197 = t47 + t129;
    let t198 = t98 - (t39 * 1.973139225219856) + (t88 * 2.818770321742652);
    let t199 = t49 + t89 - t97;
    let t200 = t49 + t134;
    let t201 = t102 - (t39 * 1.0935184556790118) + (t88 * 1.5621692223985884);
    let t202 = t50 + t90 - t101;
    let t203 = t50 + t135;
    let t204 = t146 - t59;
    let t205 = -t204;
    let t206 = t114 + (t112 - t113);
    let t207 = t39 * (2.52 + (t71 * q21));
    let t208 = t83 * (q21 * 3.6 - (q41 * 5.6) + (q42 * 5.6));
    let t209 = t208 + (c3 * t184 - (s3 * 3.08) - t207);
    let t210 = s3 * 1.54;
    let t211 = 2.2 * t86;
    let t212 = t115 - t210 + t211;
    let t213 = t146 - t69;
    let t214 = -t213;
    let t215 = t208 + (t123 - t207);
    let t216 = s4 * 1.9800000000000002;
    let t217 = t115 - t216 - t122;
    let t218 = s4 * 0.9900000000000001;
    let t219 = t115 - t218 - t124;
    let t220 = 8.0 * q21;
    let t221 = t167 + t220 + (t39 * 3.6) + (t71 * t83);
    let t222 = t84 + (t127 - t82);
    let t223 = t172 - t99;
    let t224 = t174 - t103;
    let t225 = t83 * t179
        + (q21 * 38.2 + (s3 * 8.8) + (t39 * 1.62) + (7.922783582182535 * t166));
    let t226 = t195 - t169;
    let t227 = t196 - t169;
    let t228 = t47 + t170;
    let t229 = t198 - (t30 * 1.409385160871326);
    let t230 = t198 - t130;
    let t231 = t199 - t130;
    let t232 = t49 + t187;
    let t233 = t201 - (t30 * 0.7810846111992942);
    let t234 = t201 - t132;
    let t235 = t202 - t132;
    let t236 = t50 + t188;
    let t237 = t4 * q21;
    let t238 = t138 - (t2 * 1.4) + (2.0 * t237);
    let t239 = t2 * q21;
    let t240 = t139 - (t4 * 1.4) - (2.0 * t239);
    let t241 = t18 * q21;
    let t242 = t16 * 1.4;
    let t243 = t141 - t242;
    let t244 = t243 - (2.0 * t241);
    let t245 = c2 * q21;
    let t246 = t30 * 1.8;
    let t247 = 4.0 * t110;
    let t248 = s2 * 1.4;
    let t249 = t144 - t248 - (2.0 * t245);
    let t250 = t114 + (t142 - t113);
    let t251 = t204 - t69;
    let t252 = -t251;
    let t253 = t221 - (s2 * 4.0);
    let t254 = t221 - (s2 * 2.0);
    let t255 = t154 - (t39 * 5.6) + (t83 * t220);
    let t256 = t116 + (t154 - t117);
    let t257 = t148 + t151 - t152;
    let t258 = -t256;
    let t259 = -t257;
    let t260 = t157 - (t2 * 7.909999999999999) + (10.54047114613869 * t237);
    let t261 = t158 - (t4 * 7.909999999999999) - (10.54047114613869 * t239);
    let t262 = t16 * 7.909999999999999;
    let t263 = t162 - t262 - (10.54047114613869 * t241);
    let t264 = t78 * t81;
    let t265 = t27 * 4.4;
    let t266 = t30 * 0.81;
    let t267 = 3.9613917910912675 * t163;
    let t268 = s2 * 7.909999999999999;
    let t269 = t165 - t268 - (10.54047114613869 * t245);
    let t270 = t189 - t266 - t264;
    let t271 = t30 * 0.405;
    let t272 = t189 - t271 - t79;
    let t273 = t175 - t190 - t92;
    let t274 = t175 - t192 - t94;
    let t275 = t225 - (s2 * 21.08094229227738);
    let t276 = t225 - (s2 * 10.54047114613869);
    let t277 = t229 - t171;
    let t278 = t230 - t171;
    let t279 = t231 - t171;
    let t280 = t49 + t223;
    let t281 = t233 - t173;
    let t282 = t234 - t173;
    let t283 = t235 - t173;
    let t284 = t50 + t224;
    let t285 = t238 - t1;
    let t286 = t240 - t0;
    let t287 = t22 * 1.8;
    let t288 = 4.0 * t107;
    let t289 = t244 - s1;
    let t290 = t30 * 0.9;
    let t291 = t141 - t143 - t290 - t111;
    let t292 = t215 - t246 - t247;
    let t293 = t215 - t290 - t111;
    let t294 = t206 - t216 - t122;
    let t295 = t206 - t218 - t124;
    let t296 = t16 * 2.0;
    let t297 = t253 - t296;
    let t298 = t254 - t296;
    let t299 = t255 - (t30 * 4.0);
    let t300 = t255 - t65;
    let t301 = t256 - t65;
    let t302 = t257 - t65;
    let t303 = -t300;
    let t304 = -t301;
    let t305 = -t302;
    let t306 = t260 - (t1 * 10.9);
    let t307 = t261 - (t0 * 10.9);
    let t308 = t75 * t81;
    let t309 = t19 * 4.4;
    let t310 = t22 * 0.81;
    let t311 = t263 - (s1 * 10.9);
    let t312 = q31 * (t21 + t29);
    let t313 = t161 - t164 - t271 - (1.9806958955456337 * t312) - t79;
    let t314 = t16 * 10.54047114613869;
    let t315 = t275 - t314;
    let t316 = t276 - t314;
    let t317 = t285 - c0;
    let t318 = t286 - s0;
    let t319 = t209 - t164 - t246 - t247;
    let t320 = t209 - t143 - t290 - t111;
    let t321 = t211 + (t206 - t143 - t210);
    let t322 = t299 - (t22 * 4.0);
    let t323 = t299 - t59;
    let t324 = t300 - t59;
    let t325 = t301 - t59;
    let t326 = t302 - t59;
    let t327 = -t323;
    let t328 = -t324;
    let t329 = -t325;
    let t330 = -t326;
    let t331 = t306 - (c0 * 14.9);
    let t332 = t307 - (s0 * 14.9);
    let t333 = t181 + (t178 + (t165 - t177) - t180);
    let t334 = t84 + (t185 + (t165 - t183) - t82);
    let t335 = t22 * 0.405;
    let t336 = t270 - t335 - t76;
    let t337 = t272 - t335 - t76;
    let t338 = t273 - t335 - t76;
    let t339 = t274 - t335 - t76;
    let t340 = t22 * 0.9;
    let t341 = t292 - t340 - t108;
    let t342 = t293 - t340 - t108;
    let t343 = t294 - t340 - t108;
    let t344 = t295 - t340 - t108;
    let t345 = q21 * (c2 + t18);
    let t346 = s2 * 2.8;
    let t347 = t243 - t346 - t164 - t246 - t247 - (q21 * (t18 * 2.0 + (c2 * 4.0)));
    let t348 = t291 - t242 - t248 - (2.0 * t345);
    let t349 = s2 * 15.819999999999999;
    let t350 = 3.9613917910912675 * t312;
    let t351 = q31 * (t21 * 1.9806958955456337 + (t29 * 3.9613917910912675));
    let t352 = t77 - t262 - t349 - t160 - t265 - t266 - t264 - t351
        - (q21 * (t18 * 10.54047114613869 + (c2 * 21.08094229227738)));
    let t353 = t313 - t262 - t268 - (10.54047114613869 * t345);
    let t354 = t319 - t140 - t340 - t108;
    let t355 = t320 - t140 - t340 - t108;
    let t356 = t321 - t140 - t340 - t108;
    let t357 = t182 - t160 - t265 - t335 - t266 - t76 - t264 - t351;
    let t358 = t181 + (t178 + (t313 - t177) - t180);
    let t359 = t84 + (t185 + (t313 - t183) - t82);
    *dm0 = [[[0.0; DOF]; DOF]; DOF];
    *dcm = [[[0.0; DOF]; DOF]; DOF];
    dm0[2][0][2] = t331;
    dm0[2][0][3] = t306;
    dm0[2][0][4] = t260;
    dm0[2][0][5] = t157;
    dm0[2][0][6] = t73;
    dm0[2][0][7] = t3;
    dm0[2][0][8] = t6;
    dm0[2][0][10] = t9;
    dm0[2][0][11] = t10;
    dm0[2][1][2] = t332;
    dm0[2][1][3] = t307;
    dm0[2][1][4] = t261;
    dm0[2][1][5] = t158;
    dm0[2][1][6] = t74;
    dm0[2][1][7] = t11;
    dm0[2][1][8] = t12;
    dm0[2][1][10] = t14;
    dm0[2][1][11] = t15;
    dm0[2][2][0] = t331;
    dm0[2][2][1] = t332;
    dm0[2][3][0] = t306;
    dm0[2][3][1] = t307;
    dm0[2][4][0] = t260;
    dm0[2][4][1] = t261;
    dm0[2][5][0] = t157;
    dm0[2][5][1] = t158;
    dm0[2][6][0] = t73;
    dm0[2][6][1] = t74;
    dm0[2][7][0] = t3;
    dm0[2][7][1] = t11;
    dm0[2][8][0] = t6;
    dm0[2][8][1] = t12;
    dm0[2][10][0] = t9;
    dm0[2][10][1] = t14;
    dm0[2][11][0] = t10;
    dm0[2][11][1] = t15;
    dm0[3][0][2] = t306;
    dm0[3][0][3] = t306;
    dm0[3][0][4] = t260;
    dm0[3][0][5] = t157;
    dm0[3][0][6] = t73;
    dm0[3][0][7] = t3;
    dm0[3][0][8] = t6;
    dm0[3][0][10] = t9;
    dm0[3][0][11] = t10;
    dm0[3][1][2] = t307;
    dm0[3][1][3] = t307;
    dm0[3][1][4] = t261;
    dm0[3][1][5] = t158;
    dm0[3][1][6] = t74;
    dm0[3][1][7] = t11;
    dm0[3][1][8] = t12;
    dm0[3][1][10] = t14;
    dm0[3][1][11] = t15;
    dm0[3][2][0] = t306;
    dm0[3][2][1] = t307;
    dm0[3][2][2] = s1 * -21.8 - (t16 * 15.819999999999999) - t309 - t310
        - (t241 * 21.08094229227738) - (3.9613917910912675 * t159) - t308;
    dm0[3][2][3] = t311;
    dm0[3][2][4] = t263;
    dm0[3][2][5] = t162;
    dm0[3][2][6] = t77;
    dm0[3][2][7] = t17;
    dm0[3][2][8] = t20;
    dm0[3][2][10] = t23;
    dm0[3][2][11] = t24;
    dm0[3][3][0] = t306;
    dm0[3][3][1] = t307;
    dm0[3][3][2] = t311;
    dm0[3][4][0] = t260;
    dm0[3][4][1] = t261;
    dm0[3][4][2] = t263;
    dm0[3][5][0] = t157;
    dm0[3][5][1] = t158;
    dm0[3][5][2] = t162;
    dm0[3][6][0] = t73;
    dm0[3][6][1] = t74;
    dm0[3][6][2] = t77;
    dm0[3][7][0] = t3;
    dm0[3][7][1] = t11;
    dm0[3][7][2] = t17;
    dm0[3][8][0] = t6;
    dm0[3][8][1] = t12;
    dm0[3][8][2] = t20;
    dm0[3][10][0] = t9;
    dm0[3][10][1] = t14;
    dm0[3][10][2] = t23;
    dm0[3][11][0] = t10;
    dm0[3][11][1] = t15;
    dm0[3][11][2] = t24;
    dm0[4][0][2] = t260;
    dm0[4][0][3] = t260;
    dm0[4][0][4] = t260;
    dm0[4][0][5] = t157;
    dm0[4][0][6] = t73;
    dm0[4][0][7] = t3;
    dm0[4][0][8] = t6;
    dm0[4][0][10] = t9;
    dm0[4][0][11] = t10;
    dm0[4][1][2] = t261;
    dm0[4][1][3] = t261;
    dm0[4][1][4] = t261;
    dm0[4][1][5] = t158;
    dm0[4][1][6] = t74;
    dm0[4][1][7] = t11;
    dm0[4][1][8] = t12;
    dm0[4][1][10] = t14;
    dm0[4][1][11] = t15;
    dm0[4][2][0] = t260;
    dm0[4][2][1] = t261;
    dm0[4][2][2] = t16 * -15.819999999999999 - t349 - t309 - t265 - t310 - t266 - t308
        - t350 - (21.08094229227738 * t345) - t264;
    dm0[4][2][3] = t352;
    dm0[4][2][4] = t353;
    dm0[4][2][5] = t313;
    dm0[4][2][6] = t127;
    dm0[4][2][7] = t26;
    dm0[4][2][8] = t28;
    dm0[4][2][10] = t32;
    dm0[4][2][11] = t33;
    dm0[4][3][0] = t260;
    dm0[4][3][1] = t261;
    dm0[4][3][2] = t352;
    dm0[4][3][3] = s2 * -15.819999999999999 - t265 - t266 - (t245 * 21.08094229227738)
        - t267 - t264;
    dm0[4][3][4] = t269;
    dm0[4][3][5] = t165;
    dm0[4][3][6] = t80;
    dm0[4][3][7] = t34;
    dm0[4][3][8] = t35;
    dm0[4][3][10] = t36;
    dm0[4][3][11] = t37;
    dm0[4][4][0] = t260;
    dm0[4][4][1] = t261;
    dm0[4][4][2] = t353;
    dm0[4][4][3] = t269;
    dm0[4][5][0] = t157;
    dm0[4][5][1] = t158;
    dm0[4][5][2] = t313;
    dm0[4][5][3] = t165;
    dm0[4][6][0] = t73;
    dm0[4][6][1] = t74;
    dm0[4][6][2] = t127;
    dm0[4][6][3] = t80;
    dm0[4][7][0] = t3;
    dm0[4][7][1] = t11;
    dm0[4][7][2] = t26;
    dm0[4][7][3] = t34;
    dm0[4][8][0] = t6;
    dm0[4][8][1] = t12;
    dm0[4][8][2] = t28;
    dm0[4][8][3] = t35;
    dm0[4][10][0] = t9;
    dm0[4][10][1] = t14;
    dm0[4][10][2] = t32;
    dm0[4][10][3] = t36;
    dm0[4][11][0] = t10;
    dm0[4][11][1] = t15;
    dm0[4][11][2] = t33;
    dm0[4][11][3] = t37;
    dm0[5][0][2] = t157;
    dm0[5][0][3] = t157;
    dm0[5][0][4] = t157;
    dm0[5][0][5] = t157;
    dm0[5][0][6] = t73;
    dm0[5][0][8] = t6;
    dm0[5][0][10] = t9;
    dm0[5][0][11] = t10;
    dm0[5][1][2] = t158;
    dm0[5][1][3] = t158;
    dm0[5][1][4] = t158;
    dm0[5][1][5] = t158;
    dm0[5][1][6] = t74;
    dm0[5][1][8] = t12;
    dm0[5][1][10] = t14;
    dm0[5][1][11] = t15;
    dm0[5][2][0] = t157;
    dm0[5][2][1] = t158;
    dm0[5][2][2] = t182 - t309 - t265 - t310 - t266 - t308 - t350 - t264;
    dm0[5][2][3] = t357;
    dm0[5][2][4] = t358;
    dm0[5][2][5] = t359;
    dm0[5][2][6] = t222;
    dm0[5][2][7] = t168;
    dm0[5][2][8] = t170;
    dm0[5][2][10] = t172;
    dm0[5][2][11] = t174;
    dm0[5][3][0] = t157;
    dm0[5][3][1] = t158;
    dm0[5][3][2] = t357;
    dm0[5][3][3] = t182 - t265 - t266 - t267 - t264;
    dm0[5][3][4] = t333;
    dm0[5][3][5] = t334;
    dm0[5][3][6] = t175;
    dm0[5][3][7] = t168;
    dm0[5][3][8] = t129;
    dm0[5][3][10] = t131;
    dm0[5][3][11] = t133;
    dm0[5][4][0] = t157;
    dm0[5][4][1] = t158;
    dm0[5][4][2] = t358;
    dm0[5][4][3] = t333;
    dm0[5][4][4] = t182;
    dm0[5][4][5] = t186;
    dm0[5][4][6] = t85;
    dm0[5][4][7] = t168;
    dm0[5][4][8] = t87;
    dm0[5][4][10] = t89;
    dm0[5][4][11] = t90;
    dm0[5][5][0] = t157;
    dm0[5][5][1] = t158;
    dm0[5][5][2] = t359;
    dm0[5][5][3] = t334;
    dm0[5][5][4] = t186;
    dm0[5][5][7] = t168;
    dm0[5][6][0] = t73;
    dm0[5][6][1] = t74;
    dm0[5][6][2] = t222;
    dm0[5][6][3] = t175;
    dm0[5][6][4] = t85;
    dm0[5][6][7] = t91;
    dm0[5][7][2] = t168;
    dm0[5][7][3] = t168;
    dm0[5][7][4] = t168;
    dm0[5][7][5] = t168;
    dm0[5][7][6] = t91;
    dm0[5][7][8] = t38;
    dm0[5][7][10] = t40;
    dm0[5][7][11] = t41;
    dm0[5][8][0] = t6;
    dm0[5][8][1] = t12;
    dm0[5][8][2] = t170;
    dm0[5][8][3] = t129;
    dm0[5][8][4] = t87;
    dm0[5][8][7] = t38;
    dm0[5][10][0] = t9;
    dm0[5][10][1] = t14;
    dm0[5][10][2] = t172;
    dm0[5][10][3] = t131;
    dm0[5][10][4] = t89;
    dm0[5][10][7] = t40;
    dm0[5][11][0] = t10;
    dm0[5][11][1] = t15;
    dm0[5][11][2] = t174;
    dm0[5][11][3] = t133;
    dm0[5][11][4] = t90;
    dm0[5][11][7] = t41;
    dm0[6][0][2] = t73;
    dm0[6][0][3] = t73;
    dm0[6][0][4] = t73;
    dm0[6][0][5] = t73;
    dm0[6][0][6] = t73;
    dm0[6][0][10] = t9;
    dm0[6][0][11] = t10;
    dm0[6][1][2] = t74;
    dm0[6][1][3] = t74;
    dm0[6][1][4] = t74;
    dm0[6][1][5] = t74;
    dm0[6][1][6] = t74;
    dm0[6][1][10] = t14;
    dm0[6][1][11] = t15;
    dm0[6][2][0] = t73;
    dm0[6][2][1] = t74;
    dm0[6][2][2] = t270 - t310 - t308;
    dm0[6][2][3] = t336;
    dm0[6][2][4] = t337;
    dm0[6][2][5] = t338;
    dm0[6][2][6] = t339;
    dm0[6][2][7] = t91;
    dm0[6][2][10] = t223;
    dm0[6][2][11] = t224;
    dm0[6][3][0] = t73;
    dm0[6][3][1] = t74;
    dm0[6][3][2] = t336;
    dm0[6][3][3] = t270;
    dm0[6][3][4] = t272;
    dm0[6][3][5] = t273;
    dm0[6][3][6] = t274;
    dm0[6][3][7] = t91;
    dm0[6][3][10] = t187;
    dm0[6][3][11] = t188;
    dm0[6][4][0] = t73;
    dm0[6][4][1] = t74;
    dm0[6][4][2] = t337;
    dm0[6][4][3] = t272;
    dm0[6][4][4] = t189;
    dm0[6][4][5] = t191;
    dm0[6][4][6] = t193;
    dm0[6][4][7] = t91;
    dm0[6][4][10] = t134;
    dm0[6][4][11] = t135;
    dm0[6][5][0] = t73;
    dm0[6][5][1] = t74;
    dm0[6][5][2] = t338;
    dm0[6][5][3] = t273;
    dm0[6][5][4] = t191;
    dm0[6][5][5] = t93;
    dm0[6][5][6] = t95;
    dm0[6][5][7] = t91;
    dm0[6][5][10] = t42;
    dm0[6][5][11] = t43;
    dm0[6][6][0] = t73;
    dm0[6][6][1] = t74;
    dm0[6][6][2] = t339;
    dm0[6][6][3] = t274;
    dm0[6][6][4] = t193;
    dm0[6][6][5] = t95;
    dm0[6][6][7] = t91;
    dm0[6][7][2] = t91;
    dm0[6][7][3] = t91;
    dm0[6][7][4] = t91;
    dm0[6][7][5] = t91;
    dm0[6][7][6] = t91;
    dm0[6][7][10] = t40;
    dm0[6][7][11] = t41;
    dm0[6][10][0] = t9;
    dm0[6][10][1] = t14;
    dm0[6][10][2] = t223;
    dm0[6][10][3] = t187;
    dm0[6][10][4] = t134;
    dm0[6][10][5] = t42;
    dm0[6][10][7] = t40;
    dm0[6][11][0] = t10;
    dm0[6][11][1] = t15;
    dm0[6][11][2] = t224;
    dm0[6][11][3] = t188;
    dm0[6][11][4] = t135;
    dm0[6][11][5] = t43;
    dm0[6][11][7] = t41;
    dm0[7][0][2] = t3;
    dm0[7][0][3] = t3;
    dm0[7][0][4] = t3;
    dm0[7][1][2] = t11;
    dm0[7][1][3] = t11;
    dm0[7][1][4] = t11;
    dm0[7][2][0] = t3;
    dm0[7][2][1] = t11;
    dm0[7][2][2] = t275 - (t16 * 21.08094229227738);
    dm0[7][2][3] = t315;
    dm0[7][2][4] = t316;
    dm0[7][2][5] = t194;
    dm0[7][2][6] = t96;
    dm0[7][2][8] = t44;
    dm0[7][2][10] = t45;
    dm0[7][2][11] = t46;
    dm0[7][3][0] = t3;
    dm0[7][3][1] = t11;
    dm0[7][3][2] = t315;
    dm0[7][3][3] = t275;
    dm0[7][3][4] = t276;
    dm0[7][3][5] = t194;
    dm0[7][3][6] = t96;
    dm0[7][3][8] = t44;
    dm0[7][3][10] = t45;
    dm0[7][3][11] = t46;
    dm0[7][4][0] = t3;
    dm0[7][4][1] = t11;
    dm0[7][4][2] = t316;
    dm0[7][4][3] = t276;
    dm0[7][4][4] = t225;
    dm0[7][4][5] = t194;
    dm0[7][4][6] = t96;
    dm0[7][4][8] = t44;
    dm0[7][4][10] = t45;
    dm0[7][4][11] = t46;
    dm0[7][5][2] = t194;
    dm0[7][5][3] = t194;
    dm0[7][5][4] = t194;
    dm0[7][6][2] = t96;
    dm0[7][6][3] = t96;
    dm0[7][6][4] = t96;
    dm0[7][8][2] = t44;
    dm0[7][8][3] = t44;
    dm0[7][8][4] = t44;
    dm0[7][10][2] = t45;
    dm0[7][10][3] = t45;
    dm0[7][10][4] = t45;
    dm0[7][11][2] = t46;
    dm0[7][11][3] = t46;
    dm0[7][11][4] = t46;
    dm0[8][0][2] = t6;
    dm0[8][0][3] = t6;
    dm0[8][0][4] = t6;
    dm0[8][0][5] = t6;
    dm0[8][1][2] = t12;
    dm0[8][1][3] = t12;
    dm0[8][1][4] = t12;
    dm0[8][1][5] = t12;
    dm0[8][2][0] = t6;
    dm0[8][2][1] = t12;
    dm0[8][2][2] = t195 - (t19 * 3.9613917910912675);
    dm0[8][2][3] = t226;
    dm0[8][2][4] = t227;
    dm0[8][2][5] = t228;
    dm0[8][2][7] = t38;
    dm0[8][3][0] = t6;
    dm0[8][3][1] = t12;
    dm0[8][3][2] = t226;
    dm0[8][3][3] = t195;
    dm0[8][3][4] = t196;
    dm0[8][3][5] = t197;
    dm0[8][3][7] = t38;
    dm0[8][4][0] = t6;
    dm0[8][4][1] = t12;
    dm0[8][4][2] = t227;
    dm0[8][4][3] = t196;
    dm0[8][4][4] = t136;
    dm0[8][4][5] = t137;
    dm0[8][4][7] = t38;
    dm0[8][5][0] = t6;
    dm0[8][5][1] = t12;
    dm0[8][5][2] = t228;
    dm0[8][5][3] = t197;
    dm0[8][5][4] = t137;
    dm0[8][5][5] = t47;
    dm0[8][5][7] = t38;
    dm0[8][7][2] = t38;
    dm0[8][7][3] = t38;
    dm0[8][7][4] = t38;
    dm0[8][7][5] = t38;
    dm0[9][2][2] = t48;
    dm0[9][2][3] = t48;
    dm0[9][2][4] = t48;
    dm0[9][2][5] = t48;
    dm0[9][3][2] = t48;
    dm0[9][3][3] = t48;
    dm0[9][3][4] = t48;
    dm0[9][3][5] = t48;
    dm0[9][4][2] = t48;
    dm0[9][4][3] = t48;
    dm0[9][4][4] = t48;
    dm0[9][4][5] = t48;
    dm0[9][5][2] = t48;
    dm0[9][5][3] = t48;
    dm0[9][5][4] = t48;
    dm0[9][5][5] = t48;
    dm0[10][0][2] = t9;
    dm0[10][0][3] = t9;
    dm0[10][0][4] = t9;
    dm0[10][0][5] = t9;
    dm0[10][0][6] = t9;
    dm0[10][1][2] = t14;
    dm0[10][1][3] = t14;
    dm0[10][1][4] = t14;
    dm0[10][1][5] = t14;
    dm0[10][1][6] = t14;
    dm0[10][2][0] = t9;
    dm0[10][2][1] = t14;
    dm0[10][2][2] = t229 - (t22 * 1.409385160871326);
    dm0[10][2][3] = t277;
    dm0[10][2][4] = t278;
    dm0[10][2][5] = t279;
    dm0[10][2][6] = t280;
    dm0[10][2][7] = t40;
    dm0[10][3][0] = t9;
    dm0[10][3][1] = t14;
    dm0[10][3][2] = t277;
    dm0[10][3][3] = t229;
    dm0[10][3][4] = t230;
    dm0[10][3][5] = t231;
    dm0[10][3][6] = t232;
    dm0[10][3][7] = t40;
    dm0[10][4][0] = t9;
    dm0[10][4][1] = t14;
    dm0[10][4][2] = t278;
    dm0[10][4][3] = t230;
    dm0[10][4][4] = t198;
    dm0[10][4][5] = t199;
    dm0[10][4][6] = t200;
    dm0[10][4][7] = t40;
    dm0[10][5][0] = t9;
    dm0[10][5][1] = t14;
    dm0[10][5][2] = t279;
    dm0[10][5][3] = t231;
    dm0[10][5][4] = t199;
    dm0[10][5][5] = t98;
    dm0[10][5][6] = t100;
    dm0[10][5][7] = t40;
    dm0[10][6][0] = t9;
    dm0[10][6][1] = t14;
    dm0[10][6][2] = t280;
    dm0[10][6][3] = t232;
    dm0[10][6][4] = t200;
    dm0[10][6][5] = t100;
    dm0[10][6][6] = t49;
    dm0[10][6][7] = t40;
    dm0[10][7][2] = t40;
    dm0[10][7][3] = t40;
    dm0[10][7][4] = t40;
    dm0[10][7][5] = t40;
    dm0[10][7][6] = t40;
    dm0[11][0][2] = t10;
    dm0[11][0][3] = t10;
    dm0[11][0][4] = t10;
    dm0[11][0][5] = t10;
    dm0[11][0][6] = t10;
    dm0[11][1][2] = t15;
    dm0[11][1][3] = t15;
    dm0[11][1][4] = t15;
    dm0[11][1][5] = t15;
    dm0[11][1][6] = t15;
    dm0[11][2][0] = t10;
    dm0[11][2][1] = t15;
    dm0[11][2][2] = t233 - (t22 * 0.7810846111992942);
    dm0[11][2][3] = t281;
    dm0[11][2][4] = t282;
    dm0[11][2][5] = t283;
    dm0[11][2][6] = t284;
    dm0[11][2][7] = t41;
    dm0[11][3][0] = t10;
    dm0[11][3][1] = t15;
    dm0[11][3][2] = t281;
    dm0[11][3][3] = t233;
    dm0[11][3][4] = t234;
    dm0[11][3][5] = t235;
    dm0[11][3][6] = t236;
    dm0[11][3][7] = t41;
    dm0[11][4][0] = t10;
    dm0[11][4][1] = t15;
    dm0[11][4][2] = t282;
    dm0[11][4][3] = t234;
    dm0[11][4][4] = t201;
    dm0[11][4][5] = t202;
    dm0[11][4][6] = t203;
    dm0[11][4][7] = t41;
    dm0[11][5][0] = t10;
    dm0[11][5][1] = t15;
    dm0[11][5][2] = t283;
    dm0[11][5][3] = t235;
    dm0[11][5][4] = t202;
    dm0[11][5][5] = t102;
    dm0[11][5][6] = t104;
    dm0[11][5][7] = t41;
    dm0[11][6][0] = t10;
    dm0[11][6][1] = t15;
    dm0[11][6][2] = t284;
    dm0[11][6][3] = t236;
    dm0[11][6][4] = t203;
    dm0[11][6][5] = t104;
    dm0[11][6][6] = t50;
    dm0[11][6][7] = t41;
    dm0[11][7][2] = t41;
    dm0[11][7][3] = t41;
    dm0[11][7][4] = t41;
    dm0[11][7][5] = t41;
    dm0[11][7][6] = t41;
    dcm[2][0][2] = t317;
    dcm[2][0][3] = t285;
    dcm[2][0][4] = t238;
    dcm[2][0][5] = t138;
    dcm[2][0][6] = t105;
    dcm[2][0][7] = t51;
    dcm[2][0][10] = t52;
    dcm[2][0][11] = t53;
    dcm[2][1][2] = t318;
    dcm[2][1][3] = t286;
    dcm[2][1][4] = t240;
    dcm[2][1][5] = t139;
    dcm[2][1][6] = t106;
    dcm[2][1][7] = t54;
    dcm[2][1][10] = t55;
    dcm[2][1][11] = t56;
    dcm[2][2][0] = t317;
    dcm[2][2][1] = t318;
    dcm[2][3][0] = t285;
    dcm[2][3][1] = t286;
    dcm[2][4][0] = t238;
    dcm[2][4][1] = t240;
    dcm[2][5][0] = t138;
    dcm[2][5][1] = t139;
    dcm[2][6][0] = t105;
    dcm[2][6][1] = t106;
    dcm[2][7][0] = t51;
    dcm[2][7][1] = t54;
    dcm[2][10][0] = t52;
    dcm[2][10][1] = t55;
    dcm[2][11][0] = t53;
    dcm[2][11][1] = t56;
    dcm[3][0][2] = t285;
    dcm[3][0][3] = t285;
    dcm[3][0][4] = t238;
    dcm[3][0][5] = t138;
    dcm[3][0][6] = t105;
    dcm[3][0][7] = t51;
    dcm[3][0][10] = t52;
    dcm[3][0][11] = t53;
    dcm[3][1][2] = t286;
    dcm[3][1][3] = t286;
    dcm[3][1][4] = t240;
    dcm[3][1][5] = t139;
    dcm[3][1][6] = t106;
    dcm[3][1][7] = t54;
    dcm[3][1][10] = t55;
    dcm[3][1][11] = t56;
    dcm[3][2][0] = t285;
    dcm[3][2][1] = t286;
    dcm[3][2][2] = s1 * -2.0 - (t16 * 2.8) - t160 - t287 - (4.0 * t241) - t288;
    dcm[3][2][3] = t289;
    dcm[3][2][4] = t244;
    dcm[3][2][5] = t141;
    dcm[3][2][6] = t109;
    dcm[3][2][7] = t57;
    dcm[3][2][10] = t58;
    dcm[3][2][11] = t59;
    dcm[3][3][0] = t285;
    dcm[3][3][1] = t286;
    dcm[3][3][2] = t289;
    dcm[3][4][0] = t238;
    dcm[3][4][1] = t240;
    dcm[3][4][2] = t244;
    dcm[3][5][0] = t138;
    dcm[3][5][1] = t139;
    dcm[3][5][2] = t141;
    dcm[3][6][0] = t105;
    dcm[3][6][1] = t106;
    dcm[3][6][2] = t109;
    dcm[3][7][0] = t51;
    dcm[3][7][1] = t54;
    dcm[3][7][2] = t57;
    dcm[3][10][0] = t52;
    dcm[3][10][1] = t55;
    dcm[3][10][2] = t58;
    dcm[3][11][0] = t53;
    dcm[3][11][1] = t56;
    dcm[3][11][2] = t59;
    dcm[4][0][2] = t238;
    dcm[4][0][3] = t238;
    dcm[4][0][4] = t238;
    dcm[4][0][5] = t138;
    dcm[4][0][6] = t105;
    dcm[4][0][7] = t51;
    dcm[4][0][10] = t52;
    dcm[4][0][11] = t53;
    dcm[4][1][2] = t240;
    dcm[4][1][3] = t240;
    dcm[4][1][4] = t240;
    dcm[4][1][5] = t139;
    dcm[4][1][6] = t106;
    dcm[4][1][7] = t54;
    dcm[4][1][10] = t55;
    dcm[4][1][11] = t56;
    dcm[4][2][0] = t238;
    dcm[4][2][1] = t240;
    dcm[4][2][2] = t16 * -2.8 - t346 - t160 - t164 - t287 - t246 - (4.0 * t345) - t288
        - t247;
    dcm[4][2][3] = t347;
    dcm[4][2][4] = t348;
    dcm[4][2][5] = t291;
    dcm[4][2][6] = t142;
    dcm[4][2][7] = t60;
    dcm[4][2][10] = t61;
    dcm[4][2][11] = t62;
    dcm[4][3][0] = t238;
    dcm[4][3][1] = t240;
    dcm[4][3][2] = t347;
    dcm[4][3][3] = s2 * -2.8 - t164 - t246 - (4.0 * t245) - t247;
    dcm[4][3][4] = t249;
    dcm[4][3][5] = t144;
    dcm[4][3][6] = t112;
    dcm[4][3][7] = t63;
    dcm[4][3][10] = t64;
    dcm[4][3][11] = t65;
    dcm[4][4][0] = t238;
    dcm[4][4][1] = t240;
    dcm[4][4][2] = t348;
    dcm[4][4][3] = t249;
    dcm[4][5][0] = t138;
    dcm[4][5][1] = t139;
    dcm[4][5][2] = t291;
    dcm[4][5][3] = t144;
    dcm[4][6][0] = t105;
    dcm[4][6][1] = t106;
    dcm[4][6][2] = t142;
    dcm[4][6][3] = t112;
    dcm[4][7][0] = t51;
    dcm[4][7][1] = t54;
    dcm[4][7][2] = t60;
    dcm[4][7][3] = t63;
    dcm[4][10][0] = t52;
    dcm[4][10][1] = t55;
    dcm[4][10][2] = t61;
    dcm[4][10][3] = t64;
    dcm[4][11][0] = t53;
    dcm[4][11][1] = t56;
    dcm[4][11][2] = t62;
    dcm[4][11][3] = t65;
    dcm[5][0][2] = t138;
    dcm[5][0][3] = t138;
    dcm[5][0][4] = t138;
    dcm[5][0][5] = t138;
    dcm[5][0][6] = t105;
    dcm[5][0][10] = t52;
    dcm[5][0][11] = t53;
    dcm[5][1][2] = t139;
    dcm[5][1][3] = t139;
    dcm[5][1][4] = t139;
    dcm[5][1][5] = t139;
    dcm[5][1][6] = t106;
    dcm[5][1][10] = t55;
    dcm[5][1][11] = t56;
    dcm[5][2][0] = t138;
    dcm[5][2][1] = t139;
    dcm[5][2][2] = t319 - t160 - t287 - t288;
    dcm[5][2][3] = t354;
    dcm[5][2][4] = t355;
    dcm[5][2][5] = t356;
    dcm[5][2][6] = t250;
    dcm[5][2][7] = t145;
    dcm[5][2][10] = t204;
    dcm[5][2][11] = t205;
    dcm[5][3][0] = t138;
    dcm[5][3][1] = t139;
    dcm[5][3][2] = t354;
    dcm[5][3][3] = t319;
    dcm[5][3][4] = t320;
    dcm[5][3][5] = t321;
    dcm[5][3][6] = t206;
    dcm[5][3][7] = t145;
    dcm[5][3][10] = t146;
    dcm[5][3][11] = t147;
    dcm[5][4][0] = t138;
    dcm[5][4][1] = t139;
    dcm[5][4][2] = t355;
    dcm[5][4][3] = t320;
    dcm[5][4][4] = t209;
    dcm[5][4][5] = t212;
    dcm[5][4][6] = t115;
    dcm[5][4][7] = t145;
    dcm[5][4][10] = t118;
    dcm[5][4][11] = t119;
    dcm[5][5][0] = t138;
    dcm[5][5][1] = t139;
    dcm[5][5][2] = t356;
    dcm[5][5][3] = t321;
    dcm[5][5][4] = t212;
    dcm[5][5][7] = t145;
    dcm[5][6][0] = t105;
    dcm[5][6][1] = t106;
    dcm[5][6][2] = t250;
    dcm[5][6][3] = t206;
    dcm[5][6][4] = t115;
    dcm[5][6][7] = t120;
    dcm[5][7][2] = t145;
    dcm[5][7][3] = t145;
    dcm[5][7][4] = t145;
    dcm[5][7][5] = t145;
    dcm[5][7][6] = t120;
    dcm[5][7][10] = t66;
    dcm[5][7][11] = t67;
    dcm[5][10][0] = t52;
    dcm[5][10][1] = t55;
    dcm[5][10][2] = t204;
    dcm[5][10][3] = t146;
    dcm[5][10][4] = t118;
    dcm[5][10][7] = t66;
    dcm[5][11][0] = t53;
    dcm[5][11][1] = t56;
    dcm[5][11][2] = t205;
    dcm[5][11][3] = t147;
    dcm[5][11][4] = t119;
    dcm[5][11][7] = t67;
    dcm[6][0][2] = t105;
    dcm[6][0][3] = t105;
    dcm[6][0][4] = t105;
    dcm[6][0][5] = t105;
    dcm[6][0][6] = t105;
    dcm[6][0][10] = t52;
    dcm[6][0][11] = t53;
    dcm[6][1][2] = t106;
    dcm[6][1][3] = t106;
    dcm[6][1][4] = t106;
    dcm[6][1][5] = t106;
    dcm[6][1][6] = t106;
    dcm[6][1][10] = t55;
    dcm[6][1][11] = t56;
    dcm[6][2][0] = t105;
    dcm[6][2][1] = t106;
    dcm[6][2][2] = t292 - t287 - t288;
    dcm[6][2][3] = t341;
    dcm[6][2][4] = t342;
    dcm[6][2][5] = t343;
    dcm[6][2][6] = t344;
    dcm[6][2][7] = t120;
    dcm[6][2][10] = t251;
    dcm[6][2][11] = t252;
    dcm[6][3][0] = t105;
    dcm[6][3][1] = t106;
    dcm[6][3][2] = t341;
    dcm[6][3][3] = t292;
    dcm[6][3][4] = t293;
    dcm[6][3][5] = t294;
    dcm[6][3][6] = t295;
    dcm[6][3][7] = t120;
    dcm[6][3][10] = t213;
    dcm[6][3][11] = t214;
    dcm[6][4][0] = t105;
    dcm[6][4][1] = t106;
    dcm[6][4][2] = t342;
    dcm[6][4][3] = t293;
    dcm[6][4][4] = t215;
    dcm[6][4][5] = t217;
    dcm[6][4][6] = t219;
    dcm[6][4][7] = t120;
    dcm[6][4][10] = t148;
    dcm[6][4][11] = t149;
    dcm[6][5][0] = t105;
    dcm[6][5][1] = t106;
    dcm[6][5][2] = t343;
    dcm[6][5][3] = t294;
    dcm[6][5][4] = t217;
    dcm[6][5][5] = t123;
    dcm[6][5][6] = t125;
    dcm[6][5][7] = t120;
    dcm[6][5][10] = t68;
    dcm[6][5][11] = t69;
    dcm[6][6][0] = t105;
    dcm[6][6][1] = t106;
    dcm[6][6][2] = t344;
    dcm[6][6][3] = t295;
    dcm[6][6][4] = t219;
    dcm[6][6][5] = t125;
    dcm[6][6][7] = t120;
    dcm[6][7][2] = t120;
    dcm[6][7][3] = t120;
    dcm[6][7][4] = t120;
    dcm[6][7][5] = t120;
    dcm[6][7][6] = t120;
    dcm[6][7][10] = t66;
    dcm[6][7][11] = t67;
    dcm[6][10][0] = t52;
    dcm[6][10][1] = t55;
    dcm[6][10][2] = t251;
    dcm[6][10][3] = t213;
    dcm[6][10][4] = t148;
    dcm[6][10][5] = t68;
    dcm[6][10][7] = t66;
    dcm[6][11][0] = t53;
    dcm[6][11][1] = t56;
    dcm[6][11][2] = t252;
    dcm[6][11][3] = t214;
    dcm[6][11][4] = t149;
    dcm[6][11][5] = t69;
    dcm[6][11][7] = t67;
    dcm[7][0][2] = t51;
    dcm[7][0][3] = t51;
    dcm[7][0][4] = t51;
    dcm[7][1][2] = t54;
    dcm[7][1][3] = t54;
    dcm[7][1][4] = t54;
    dcm[7][2][0] = t51;
    dcm[7][2][1] = t54;
    dcm[7][2][2] = t253 - (t16 * 4.0);
    dcm[7][2][3] = t297;
    dcm[7][2][4] = t298;
    dcm[7][2][5] = t150;
    dcm[7][2][6] = t126;
    dcm[7][2][10] = t67;
    dcm[7][2][11] = t66;
    dcm[7][3][0] = t51;
    dcm[7][3][1] = t54;
    dcm[7][3][2] = t297;
    dcm[7][3][3] = t253;
    dcm[7][3][4] = t254;
    dcm[7][3][5] = t150;
    dcm[7][3][6] = t126;
    dcm[7][3][10] = t67;
    dcm[7][3][11] = t66;
    dcm[7][4][0] = t51;
    dcm[7][4][1] = t54;
    dcm[7][4][2] = t298;
    dcm[7][4][3] = t254;
    dcm[7][4][4] = t221;
    dcm[7][4][5] = t150;
    dcm[7][4][6] = t126;
    dcm[7][4][10] = t67;
    dcm[7][4][11] = t66;
    dcm[7][5][2] = t150;
    dcm[7][5][3] = t150;
    dcm[7][5][4] = t150;
    dcm[7][6][2] = t126;
    dcm[7][6][3] = t126;
    dcm[7][6][4] = t126;
    dcm[7][10][2] = t67;
    dcm[7][10][3] = t67;
    dcm[7][10][4] = t67;
    dcm[7][11][2] = t66;
    dcm[7][11][3] = t66;
    dcm[7][11][4] = t66;
    dcm[10][0][2] = t52;
    dcm[10][0][3] = t52;
    dcm[10][0][4] = t52;
    dcm[10][0][5] = t52;
    dcm[10][0][6] = t52;
    dcm[10][1][2] = t55;
    dcm[10][1][3] = t55;
    dcm[10][1][4] = t55;
    dcm[10][1][5] = t55;
    dcm[10][1][6] = t55;
    dcm[10][2][0] = t52;
    dcm[10][2][1] = t55;
    dcm[10][2][2] = t322;
    dcm[10][2][3] = t323;
    dcm[10][2][4] = t324;
    dcm[10][2][5] = t325;
    dcm[10][2][6] = t326;
    dcm[10][2][7] = t66;
    dcm[10][3][0] = t52;
    dcm[10][3][1] = t55;
    dcm[10][3][2] = t323;
    dcm[10][3][3] = t299;
    dcm[10][3][4] = t300;
    dcm[10][3][5] = t301;
    dcm[10][3][6] = t302;
    dcm[10][3][7] = t66;
    dcm[10][4][0] = t52;
    dcm[10][4][1] = t55;
    dcm[10][4][2] = t324;
    dcm[10][4][3] = t300;
    dcm[10][4][4] = t255;
    dcm[10][4][5] = t256;
    dcm[10][4][6] = t257;
    dcm[10][4][7] = t66;
    dcm[10][5][0] = t52;
    dcm[10][5][1] = t55;
    dcm[10][5][2] = t325;
    dcm[10][5][3] = t301;
    dcm[10][5][4] = t256;
    dcm[10][5][5] = t154;
    dcm[10][5][6] = t155;
    dcm[10][5][7] = t66;
    dcm[10][6][0] = t52;
    dcm[10][6][1] = t55;
    dcm[10][6][2] = t326;
    dcm[10][6][3] = t302;
    dcm[10][6][4] = t257;
    dcm[10][6][5] = t155;
    dcm[10][6][6] = t71;
    dcm[10][6][7] = t66;
    dcm[10][7][2] = t66;
    dcm[10][7][3] = t66;
    dcm[10][7][4] = t66;
    dcm[10][7][5] = t66;
    dcm[10][7][6] = t66;
    dcm[11][0][2] = t53;
    dcm[11][0][3] = t53;
    dcm[11][0][4] = t53;
    dcm[11][0][5] = t53;
    dcm[11][0][6] = t53;
    dcm[11][1][2] = t56;
    dcm[11][1][3] = t56;
    dcm[11][1][4] = t56;
    dcm[11][1][5] = t56;
    dcm[11][1][6] = t56;
    dcm[11][2][0] = t53;
    dcm[11][2][1] = t56;
    dcm[11][2][2] = -t322;
    dcm[11][2][3] = t327;
    dcm[11][2][4] = t328;
    dcm[11][2][5] = t329;
    dcm[11][2][6] = t330;
    dcm[11][2][7] = t67;
    dcm[11][3][0] = t53;
    dcm[11][3][1] = t56;
    dcm[11][3][2] = t327;
    dcm[11][3][3] = -t299;
    dcm[11][3][4] = t303;
    dcm[11][3][5] = t304;
    dcm[11][3][6] = t305;
    dcm[11][3][7] = t67;
    dcm[11][4][0] = t53;
    dcm[11][4][1] = t56;
    dcm[11][4][2] = t328;
    dcm[11][4][3] = t303;
    dcm[11][4][4] = -t255;
    dcm[11][4][5] = t258;
    dcm[11][4][6] = t259;
    dcm[11][4][7] = t67;
    dcm[11][5][0] = t53;
    dcm[11][5][1] = t56;
    dcm[11][5][2] = t329;
    dcm[11][5][3] = t304;
    dcm[11][5][4] = t258;
    dcm[11][5][5] = -t154;
    dcm[11][5][6] = t156;
    dcm[11][5][7] = t67;
    dcm[11][6][0] = t53;
    dcm[11][6][1] = t56;
    dcm[11][6][2] = t330;
    dcm[11][6][3] = t305;
    dcm[11][6][4] = t259;
    dcm[11][6][5] = t156;
    dcm[11][6][6] = 8.0 * (-t70);
    dcm[11][6][7] = t67;
    dcm[11][7][2] = t67;
    dcm[11][7][3] = t67;
    dcm[11][7][4] = t67;
    dcm[11][7][5] = t67;
    dcm[11][7][6] = t67;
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
    let q21 = zeta[7];
    let t3 = t1 * c2 + (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t4 = t2 * c3 - (t3 * s3);
    let t5 = t3 * c3 + (t2 * s3);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t6 = t4 * c4 - (t5 * s4);
    let t7 = t5 * c4 + (t4 * s4);
    let q41 = zeta[10];
    let q42 = zeta[11];
    let t8 = q41 - q42;
    let y0 = zeta[1];
    [
        t0 + (x0 + c0) + (t2 * 1.4) - (q21 * t3 * 2.0) + (t4 * 1.1) + (t6 * 0.9)
            - (t7 * t8 * 2.0),
        t1 + (s0 + y0) + (t3 * 1.4) + (2.0 * (t2 * q21)) + (t5 * 1.1) + (t7 * 0.9)
            + (2.0 * (t6 * t8)),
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
    let t3 = t1 * c2 - (t0 * s2);
    let s3 = trig.sin[3];
    let c3 = trig.cos[3];
    let t4 = t2 * c3 + (t3 * s3);
    let t5 = t3 * c3 - (t2 * s3);
    let s4 = trig.sin[4];
    let c4 = trig.cos[4];
    let t6 = t4 * c4 + (t5 * s4);
    let t7 = t6 * 2.0;
    let t8 = t3 * 2.0;
    let t9 = t5 * c4 - (t4 * s4);
    let t10 = 2.0 * t9;
    let q41 = zeta[10];
    let q42 = zeta[11];
    let t11 = q41 - q42;
    let t12 = t6 * -0.9 - (t10 * t11);
    let t13 = t9 * 0.9 - (t7 * t11);
    let t14 = t12 - (t4 * 1.1);
    let t15 = t13 + (t5 * 1.1);
    let q21 = zeta[7];
    let t16 = t14 - (t2 * 1.4) - (t8 * q21);
    let t17 = t15 + (t3 * 1.4) - (2.0 * (t2 * q21));
    let t18 = t16 - t0;
    let t19 = t1 + t17;
    jp[0][0] = 1.0;
    jp[0][1] = 0.0;
    jp[0][2] = t18 - s0;
    jp[0][3] = t18;
    jp[0][4] = t16;
    jp[0][5] = t14;
    jp[0][6] = t12;
    jp[0][7] = t2 * -2.0;
    jp[0][8] = 0.0;
    jp[0][9] = 0.0;
    jp[0][10] = -2.0 * t6;
    jp[0][11] = t7;
    jp[1][0] = 0.0;
    jp[1][1] = 1.0;
    jp[1][2] = c0 + t19;
    jp[1][3] = t19;
    jp[1][4] = t17;
    jp[1][5] = t15;
    jp[1][6] = t13;
    jp[1][7] = t8;
    jp[1][8] = 0.0;
    jp[1][9] = 0.0;
    jp[1][10] = t10;
    jp[1][11] = -2.0 * t9;
}

/// Mode shape φ of modal coordinate `mode` (0-based among the [`MODES`], ζ order: `ζ[MODE_START + mode]`) at `x` (m) from the root of its link [`MODE_LINK`], 0 ≤ x ≤ l ([`LINK_LENGTHS`]): the Euler–Bernoulli eigenfunction of the derivation, normalised to ∫₀ˡ φ² dx = l (docs/model.md §1.4), so the link deflects by u(x) = Σ φ(x) q over its modes. A `mode` ≥ [`MODES`] has no shape and gives 0.0.
pub fn mode_shape(mode: usize, x: f64) -> f64 {
    match mode {
        0 => {
            clamped_free(
                modal::LINK2_MODE1_BETA,
                modal::LINK2_MODE1_SIGMA,
                modal::LINK2_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        1 => pinned_pinned(modal::LINK3_MODE1_BETA, x),
        2 => pinned_pinned(modal::LINK3_MODE2_BETA, x),
        3 => {
            clamped_free(
                modal::LINK4_MODE1_BETA,
                modal::LINK4_MODE1_SIGMA,
                modal::LINK4_MODE1_ONE_MINUS_SIGMA,
                x,
            )
        }
        4 => {
            clamped_free(
                modal::LINK4_MODE2_BETA,
                modal::LINK4_MODE2_SIGMA,
                modal::LINK4_MODE2_ONE_MINUS_SIGMA,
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
    /// Link 2, mode 1: wavenumber β (1/m).
    pub const LINK2_MODE1_BETA: f64 = 1.3393600490799724;
    /// Link 2, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK2_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 2, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK2_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 2, mode 1: tip deflection φ(l).
    pub const LINK2_MODE1_TIP: f64 = 2.0;
    /// Link 2, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK2_MODE1_INTEGRAL: f64 = 1.0961884584554757;
    /// Link 2, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK2_MODE1_FIRST_MOMENT: f64 = 1.114898457671425;
    /// Link 2, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK2_MODE1_STIFFNESS: f64 = 270.3140678205436;
    /// Link 3, mode 1: wavenumber β (1/m).
    pub const LINK3_MODE1_BETA: f64 = 2.855993321445266;
    /// Link 3, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK3_MODE1_SIGMA: f64 = 0.0;
    /// Link 3, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK3_MODE1_ONE_MINUS_SIGMA: f64 = 1.0;
    /// Link 3, mode 1: tip deflection φ(l).
    pub const LINK3_MODE1_TIP: f64 = 0.0;
    /// Link 3, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK3_MODE1_INTEGRAL: f64 = 0.9903479477728169;
    /// Link 3, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK3_MODE1_FIRST_MOMENT: f64 = 0.5446913712750493;
    /// Link 3, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK3_MODE1_STIFFNESS: f64 = 3293.3201326296826;
    /// Link 3, mode 2: wavenumber β (1/m).
    pub const LINK3_MODE2_BETA: f64 = 5.711986642890532;
    /// Link 3, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK3_MODE2_SIGMA: f64 = 0.0;
    /// Link 3, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK3_MODE2_ONE_MINUS_SIGMA: f64 = 1.0;
    /// Link 3, mode 2: tip deflection φ(l).
    pub const LINK3_MODE2_TIP: f64 = 0.0;
    /// Link 3, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK3_MODE2_INTEGRAL: f64 = 0.0;
    /// Link 3, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK3_MODE2_FIRST_MOMENT: f64 = -0.27234568563752465;
    /// Link 3, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK3_MODE2_STIFFNESS: f64 = 52693.12212207492;
    /// Link 4, mode 1: wavenumber β (1/m).
    pub const LINK4_MODE1_BETA: f64 = 2.083448965235512;
    /// Link 4, mode 1: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK4_MODE1_SIGMA: f64 = 0.7340955137589127;
    /// Link 4, mode 1: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK4_MODE1_ONE_MINUS_SIGMA: f64 = 0.26590448624108726;
    /// Link 4, mode 1: tip deflection φ(l).
    pub const LINK4_MODE1_TIP: f64 = 2.0;
    /// Link 4, mode 1: ∫₀ˡ φ dx (m).
    pub const LINK4_MODE1_INTEGRAL: f64 = 0.704692580435663;
    /// Link 4, mode 1: ∫₀ˡ x φ dx (m²).
    pub const LINK4_MODE1_FIRST_MOMENT: f64 = 0.4607488524050276;
    /// Link 4, mode 1: modal stiffness EI β⁴ l (N/m).
    pub const LINK4_MODE1_STIFFNESS: f64 = 423.94936105371005;
    /// Link 4, mode 2: wavenumber β (1/m).
    pub const LINK4_MODE2_BETA: f64 = 5.21565681441575;
    /// Link 4, mode 2: cantilever shape coefficient σ (0 for pinned-pinned).
    pub const LINK4_MODE2_SIGMA: f64 = 1.0184673187592195;
    /// Link 4, mode 2: 1 − σ, computed without cancellation (1 for pinned-pinned).
    pub const LINK4_MODE2_ONE_MINUS_SIGMA: f64 = -0.018467318759219403;
    /// Link 4, mode 2: tip deflection φ(l).
    pub const LINK4_MODE2_TIP: f64 = -2.0;
    /// Link 4, mode 2: ∫₀ˡ φ dx (m).
    pub const LINK4_MODE2_INTEGRAL: f64 = 0.3905423055996471;
    /// Link 4, mode 2: ∫₀ˡ x φ dx (m²).
    pub const LINK4_MODE2_FIRST_MOMENT: f64 = 0.07352109737797333;
    /// Link 4, mode 2: modal stiffness EI β⁴ l (N/m).
    pub const LINK4_MODE2_STIFFNESS: f64 = 16650.165243942774;
}

/// Physical parameters of the model file.
pub mod parameters {
    /// Base mass m0 (kg).
    pub const BASE_MASS: f64 = 30.0;
    /// Base moment of inertia J0 (kg·m²).
    pub const BASE_INERTIA: f64 = 20.0;
    /// Base centre of mass to joint 1 (m).
    pub const JOINT_OFFSET: f64 = 1.0;
    /// Number of links.
    pub const LINKS: usize = 4;
    /// Link lengths l (m).
    pub const LENGTH: [f64; LINKS] = [1.0, 1.4, 1.1, 0.9];
    /// Linear densities ρ (kg/m).
    pub const DENSITY: [f64; LINKS] = [5.0, 2.5, 2.0, 1.0];
    /// Flexural rigidities EI (N·m²), 0 for rigid links.
    pub const FLEXURAL_RIGIDITY: [f64; LINKS] = [0.0, 60.0, 45.0, 25.0];
    /// Hub point masses at each link's root joint (kg).
    pub const HUB_MASS: [f64; LINKS] = [1.5, 1.0, 0.8, 0.0];
    /// Retained modes per link.
    pub const MODES: [usize; LINKS] = [0, 1, 2, 2];
    /// Boundary conditions per link.
    pub const BOUNDARY: [&str; LINKS] = [
        "rigid",
        "clamped-free",
        "pinned-pinned",
        "clamped-free",
    ];
}
