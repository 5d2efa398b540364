//! The Lagrangian of the chain (docs/model.md §1–2) as symbolic matrices.
//!
//! Every body's position is a sum of terms `R(α_f)·v·b(x)`: a frame angle `α_f`, a local
//! vector `v` of expressions and a shape function `b ∈ {1, x, φⱼ}`. Jacobian columns keep
//! that form, so `Mᵢⱼ = Σ ∫ρ ∂r/∂ζᵢ·∂r/∂ζⱼ` reduces to mass-weighted integrals of shape
//! products times `R(α_a)u·R(α_b)v = cos(α_b−α_a) u·v − sin(α_b−α_a) u×v`, which keeps
//! relative angles symbolic instead of leaving trigonometric identities to a simplifier.

use crate::expr::{ExprId, ExprStore, SymId};
use crate::model::{BaseKind, Boundary, Model, NextFrame};
use crate::modes::LinkModes;

/// Shape function of a material point's position along a link.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Shape {
    One,
    X,
    Phi(usize),
    /// `Gjk(x)` of the axial shortening, pair index into [`crate::modes::Shortening::pairs`].
    Short(usize),
}

/// A frame angle: Σ coefficient·symbol over joint angles (coefficient 1) and, past a
/// tip-tangent link, its modal coordinates (coefficient φ′(l)).
type Angle = Vec<(ExprId, f64)>;

/// The tip slope w′i(li) = Σj φ′ij(li) qij of a tip-tangent link, which turns every frame
/// outboard of it: an extra angle of `Trig`.
#[derive(Clone, Debug)]
pub struct TipSlope {
    /// The link (0-based).
    pub link: usize,
    /// `Σj φ′ij(li) qij`.
    pub expr: ExprId,
    /// A symbol that appears in no expression, naming the slope's sine and cosine inputs.
    pub symbol: SymId,
    /// `(index in ζ, φ′ij(li))` of each term.
    pub terms: Vec<(usize, f64)>,
    /// Position in the chain's angle order: the slope precedes the joint angle
    /// `angle_indices[before]`.
    pub before: usize,
}

/// One term `R(α_frame)·v·shape(x)` of a position or a Jacobian column.
#[derive(Clone, Debug)]
struct Term {
    frame: usize,
    shape: Shape,
    v: [ExprId; 2],
}

/// A body: a point mass or a beam, with the Gram matrix of its shape functions.
struct Body {
    terms: Vec<Term>,
    /// `∫ρ b_a b_b dx` (or the point mass for `One·One`).
    gram: Box<dyn Fn(Shape, Shape) -> f64>,
    /// True for the payload, whose mass is the symbol m.
    payload: bool,
}

/// The matrices of the dynamics, in one form.
pub struct Matrices {
    /// Mass matrix without the payload.
    pub m0: Vec<Vec<ExprId>>,
    /// Payload regressor of the mass matrix.
    pub cm: Vec<Vec<ExprId>>,
    /// ∂M0/∂ζk, [k][i][j].
    pub dm0: Vec<Vec<Vec<ExprId>>>,
    /// ∂Cm/∂ζk, [k][i][j].
    pub dcm: Vec<Vec<Vec<ExprId>>>,
    /// Coriolis matrix without the payload.
    pub h0: Vec<Vec<ExprId>>,
    /// Payload regressor of the Coriolis matrix.
    pub ch: Vec<Vec<ExprId>>,
    /// Coriolis and centrifugal forces H0·ζ̇.
    pub c0: Vec<ExprId>,
    /// Their payload regressor CH·ζ̇.
    pub cc: Vec<ExprId>,
    /// Payload point rp, [x, y].
    pub rp: Vec<ExprId>,
    /// Its Jacobian Jp = ∂rp/∂ζ, [axis][coordinate].
    pub jp: Vec<Vec<ExprId>>,
}

/// Symbolic dynamics of one model.
pub struct Dynamics {
    /// The expression store holding everything below.
    pub store: ExprStore,
    /// Coordinate names, in order.
    pub names: Vec<String>,
    /// Symbols ζ.
    pub zeta: Vec<ExprId>,
    /// Symbols ζ̇.
    pub zeta_dot: Vec<ExprId>,
    /// Positions in ζ of the joint angles θ0 (if free-floating), θ1, …, θN.
    pub angle_indices: Vec<usize>,
    /// Mass matrix without the payload, N×N.
    pub m0: Vec<Vec<ExprId>>,
    /// Payload mass-matrix regressor: M = M0 + m·Cm.
    pub cm: Vec<Vec<ExprId>>,
    /// ∂M0/∂ζk, indexed [k][i][j].
    pub dm0: Vec<Vec<Vec<ExprId>>>,
    /// ∂Cm/∂ζk, indexed [k][i][j].
    pub dcm: Vec<Vec<Vec<ExprId>>>,
    /// Christoffel Coriolis matrix of M0.
    pub h0: Vec<Vec<ExprId>>,
    /// Christoffel Coriolis matrix of Cm: H = H0 + m·CH.
    pub ch: Vec<Vec<ExprId>>,
    /// Coriolis and centrifugal forces H0·ζ̇ (what the plant needs, cheaper than H0).
    pub c0: Vec<ExprId>,
    /// CH·ζ̇.
    pub cc: Vec<ExprId>,
    /// Payload point rp(ζ) = [x, y] (inertial frame; a fixed base's mount frame), expanded.
    pub payload_position: Vec<ExprId>,
    /// Its Jacobian Jp = ∂rp/∂ζ, 2 × N, `[axis][coordinate]`: Cm = Jpᵀ Jp.
    pub payload_jacobian: Vec<Vec<ExprId>>,
    /// Diagonal of K.
    pub stiffness: Vec<f64>,
    /// Modes of each link.
    pub link_modes: Vec<LinkModes>,
    /// Tip slopes of the tip-tangent links with modes, from the base outwards.
    pub tip_slopes: Vec<TipSlope>,
    /// The same matrices in nested (Horner) form, which is what gets emitted.
    pub nested: Matrices,
}

impl Dynamics {
    /// Derives M0, Cm, their partial derivatives, H0, CH, K, and the payload point rp with
    /// its Jacobian Jp for a model.
    pub fn derive(model: &Model) -> Dynamics {
        let mut s = ExprStore::new();
        let names = model.coordinate_names();
        let n = names.len();
        let zeta: Vec<ExprId> = names.iter().map(|nm| s.symbol(nm)).collect();
        let zeta_dot: Vec<ExprId> = names
            .iter()
            .map(|nm| s.symbol(&format!("{nm}_dot")))
            .collect();
        let link_modes: Vec<LinkModes> = LinkModes::chain(&model.links);
        let free = model.is_free_floating();
        let n_links = model.links.len();
        // ζ = [x0, y0, θ0 (free-floating only), θ1 … θN, modes link by link]: `Layout`.
        let layout = model.layout();
        let angle_indices: Vec<usize> = layout.angle_indices().collect();
        // θ0 is the base attitude, the last base coordinate; θ1 … θN are the joints.
        let theta = |i: usize| {
            zeta[if i == 0 {
                layout.joint_start() - 1
            } else {
                layout.joint(i)
            }]
        };
        let modal_start: Vec<usize> = (0..n_links).map(|i| layout.link_mode_start(i)).collect();

        // Frame f: 0 inertial, 1 base, 1 + i link i; its angle is the sum of these terms: the
        // joint angles, and past a tip-tangent link the tip slope Σj φ′ij(li) qij.
        let mut frame_angles: Vec<Angle> =
            vec![vec![], if free { vec![(theta(0), 1.0)] } else { vec![] }];
        let mut tip_slopes: Vec<TipSlope> = Vec::new();
        for i in 1..=n_links {
            let mut a = frame_angles[i].clone();
            if i >= 2 && model.links[i - 2].next_frame == NextFrame::TipTangent {
                let lm = &link_modes[i - 2];
                let terms: Vec<(usize, f64)> = lm
                    .modes
                    .iter()
                    .enumerate()
                    .map(|(j, m)| (modal_start[i - 2] + j, m.slope))
                    .collect();
                a.extend(terms.iter().map(|&(k, c)| (zeta[k], c)));
                if !terms.is_empty() {
                    let ops: Vec<(ExprId, f64)> =
                        terms.iter().map(|&(k, c)| (zeta[k], c)).collect();
                    let expr = s.linear(&ops);
                    let marker = s.symbol(&format!("tip_slope{}", i - 1));
                    tip_slopes.push(TipSlope {
                        link: i - 2,
                        expr,
                        symbol: s.as_symbol(marker).expect("symbol"),
                        terms,
                        before: angle_indices
                            .iter()
                            .position(|&k| zeta[k] == theta(i))
                            .expect("joint angle"),
                    });
                }
            }
            a.push((theta(i), 1.0));
            frame_angles.push(a);
        }

        let zero = s.zero();
        let mut bodies: Vec<Body> = Vec::new();
        let mut joint: Vec<Term> = Vec::new();
        if let BaseKind::FreeFloating { mass, .. } = model.base.kind {
            let r0 = vec![Term {
                frame: 0,
                shape: Shape::One,
                v: [zeta[0], zeta[1]],
            }];
            bodies.push(Body {
                terms: r0.clone(),
                gram: point_gram(mass),
                payload: false,
            });
            joint = r0;
        }
        let l0 = s.num(model.base.joint_offset);
        joint.push(Term {
            frame: 1,
            shape: Shape::One,
            v: [l0, zero],
        });

        for (i, (link, lm)) in model.links.iter().zip(&link_modes).enumerate() {
            let frame = 2 + i;
            if link.hub_mass > 0.0 {
                bodies.push(Body {
                    terms: joint.clone(),
                    gram: point_gram(link.hub_mass),
                    payload: false,
                });
            }
            let one = s.num(1.0);
            let mut field = joint.clone();
            field.push(Term {
                frame,
                shape: Shape::X,
                v: [one, zero],
            });
            let q: Vec<ExprId> = (0..link.modes).map(|j| zeta[modal_start[i] + j]).collect();
            for (j, &qj) in q.iter().enumerate() {
                field.push(Term {
                    frame,
                    shape: Shape::Phi(j),
                    v: [zero, qj],
                });
            }
            // Foreshortening: u(x) = −½ Σjk qj qk Gjk(x), each unordered pair once.
            let shortening: Vec<ExprId> = match &lm.shortening {
                None => Vec::new(),
                Some(sh) => sh
                    .pairs
                    .iter()
                    .map(|&(j, k)| {
                        let c = if j == k { -0.5 } else { -1.0 };
                        let qq = s.mul2(q[j], q[k]);
                        s.scale(c, qq)
                    })
                    .collect(),
            };
            for (p, &u) in shortening.iter().enumerate() {
                field.push(Term {
                    frame,
                    shape: Shape::Short(p),
                    v: [u, zero],
                });
            }
            bodies.push(Body {
                terms: field,
                gram: beam_gram(link.density, lm),
                payload: false,
            });
            let mut end: Vec<(ExprId, f64)> = vec![(s.num(1.0), link.length)];
            if let Some(sh) = &lm.shortening {
                end.extend(shortening.iter().zip(&sh.end).map(|(&u, &g)| (u, g)));
            }
            let l = s.linear(&end);
            let tip: Vec<(ExprId, f64)> = q
                .iter()
                .zip(&lm.modes)
                .map(|(&qj, m)| (qj, m.tip))
                .collect();
            let deflection = s.linear(&tip);
            joint.push(Term {
                frame,
                shape: Shape::One,
                v: [l, deflection],
            });
        }
        debug_assert!(model
            .links
            .iter()
            .all(|l| l.boundary != Boundary::Rigid || l.modes == 0));
        let payload_terms = joint.clone();
        bodies.push(Body {
            terms: joint,
            gram: point_gram(1.0),
            payload: true,
        });

        let syms: Vec<SymId> = zeta
            .iter()
            .map(|&z| s.as_symbol(z).expect("symbol"))
            .collect();
        let mut m0 = vec![vec![zero; n]; n];
        let mut cm = vec![vec![zero; n]; n];
        for body in &bodies {
            let jac: Vec<Vec<Term>> = (0..n)
                .map(|k| jacobian_column(&mut s, &body.terms, &frame_angles, syms[k], zeta[k]))
                .collect();
            let target = if body.payload { &mut cm } else { &mut m0 };
            for a in 0..n {
                for b in a..n {
                    let e = gram_dot(&mut s, &jac[a], &jac[b], &*body.gram, &frame_angles);
                    let sum = s.add2(target[a][b], e);
                    target[a][b] = sum;
                }
            }
        }
        if let BaseKind::FreeFloating { inertia, .. } = model.base.kind {
            let j0 = s.num(inertia);
            m0[2][2] = s.add2(m0[2][2], j0);
        }
        for mat in [&mut m0, &mut cm] {
            symmetrize_expanded(&mut s, mat);
        }
        let partials = |s: &mut ExprStore, mat: &Vec<Vec<ExprId>>| -> Vec<Vec<Vec<ExprId>>> {
            syms.iter()
                .map(|&k| {
                    mat.iter()
                        .map(|row| row.iter().map(|&e| s.diff(e, k)).collect())
                        .collect()
                })
                .collect()
        };
        let dm0 = partials(&mut s, &m0);
        let dcm = partials(&mut s, &cm);
        let h0 = christoffel(&mut s, &dm0, &zeta_dot);
        let ch = christoffel(&mut s, &dcm, &zeta_dot);
        let c0 = forces(&mut s, &h0, &zeta_dot);
        let cc = forces(&mut s, &ch, &zeta_dot);

        let mut stiffness = vec![0.0; n];
        for (i, lm) in link_modes.iter().enumerate() {
            for (j, m) in lm.modes.iter().enumerate() {
                stiffness[modal_start[i] + j] = m.stiffness;
            }
        }
        let mat = |s: &mut ExprStore, m: &Vec<Vec<ExprId>>| -> Vec<Vec<ExprId>> {
            m.iter()
                .map(|row| row.iter().map(|&e| s.horner(e)).collect())
                .collect()
        };
        let nested = Matrices {
            m0: mat(&mut s, &m0),
            cm: mat(&mut s, &cm),
            dm0: dm0.iter().map(|m| mat(&mut s, m)).collect(),
            dcm: dcm.iter().map(|m| mat(&mut s, m)).collect(),
            h0: mat(&mut s, &h0),
            ch: mat(&mut s, &ch),
            c0: vec![],
            cc: vec![],
            rp: vec![],
            jp: vec![],
        };
        // The forces are quadratic in ζ̇: nest by the rates first.
        let rates: Vec<SymId> = zeta_dot
            .iter()
            .map(|&z| s.as_symbol(z).expect("symbol"))
            .collect();
        s.set_horner_preferred(&rates);
        let mut nested = nested;
        nested.c0 = c0.iter().map(|&e| s.horner(e)).collect();
        nested.cc = cc.iter().map(|&e| s.horner(e)).collect();
        s.set_horner_preferred(&[]);
        // The payload point rp = r0 + R(θ0)(l0, 0) + Σi R(αi)(li, Σj φij(li) qij) (a fixed
        // base starts at (l0, 0)) and its Jacobian Jp = ∂rp/∂ζ. Derived last, so that the
        // expressions above keep their ids, hence their canonical term order and emitted code.
        let payload_position = point_position(&mut s, &payload_terms, &frame_angles);
        let payload_jacobian: Vec<Vec<ExprId>> = payload_position
            .iter()
            .map(|&r| {
                zeta.iter()
                    .map(|&z| {
                        let k = s.as_symbol(z).expect("symbol");
                        let d = s.diff(r, k);
                        s.expand(d)
                    })
                    .collect()
            })
            .collect();
        nested.rp = payload_position.iter().map(|&e| s.horner(e)).collect();
        nested.jp = mat(&mut s, &payload_jacobian);
        Dynamics {
            store: s,
            names,
            zeta,
            zeta_dot,
            angle_indices,
            m0,
            cm,
            dm0,
            dcm,
            h0,
            ch,
            c0,
            cc,
            payload_position,
            payload_jacobian,
            stiffness,
            link_modes,
            tip_slopes,
            nested,
        }
    }

    /// Number of generalized coordinates.
    pub fn dof(&self) -> usize {
        self.names.len()
    }
}

/// Expands the upper triangle to canonical sums of monomials and mirrors it.
fn symmetrize_expanded(s: &mut ExprStore, mat: &mut [Vec<ExprId>]) {
    for (a, row) in mat.iter_mut().enumerate() {
        for e in row.iter_mut().skip(a) {
            *e = s.expand(*e);
        }
    }
    let upper: Vec<Vec<ExprId>> = mat.to_vec();
    for (a, row) in mat.iter_mut().enumerate() {
        for (b, e) in row.iter_mut().enumerate().take(a) {
            *e = upper[b][a];
        }
    }
}

fn point_gram(mass: f64) -> Box<dyn Fn(Shape, Shape) -> f64> {
    Box::new(move |a, b| match (a, b) {
        (Shape::One, Shape::One) => mass,
        _ => unreachable!("point masses have only the constant shape"),
    })
}

fn beam_gram(rho: f64, lm: &LinkModes) -> Box<dyn Fn(Shape, Shape) -> f64> {
    let l = lm.length;
    let integral: Vec<f64> = lm.modes.iter().map(|m| m.integral).collect();
    let moment: Vec<f64> = lm.modes.iter().map(|m| m.first_moment).collect();
    let gram = lm.gram.clone();
    let short = lm.shortening.clone();
    Box::new(move |a, b| {
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        if let Shape::Short(q) = b {
            let sh = short
                .as_ref()
                .expect("shortening shapes need their integrals");
            return rho
                * match a {
                    Shape::One => sh.integral[q],
                    Shape::X => sh.first_moment[q],
                    Shape::Phi(m) => sh.with_mode[m][q],
                    Shape::Short(p) => sh.product[p][q],
                };
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        rho * match (a, b) {
            (Shape::One, Shape::One) => l,
            (Shape::One, Shape::X) => l * l / 2.0,
            (Shape::X, Shape::X) => l * l * l / 3.0,
            (Shape::One, Shape::Phi(j)) => integral[j],
            (Shape::X, Shape::Phi(j)) => moment[j],
            // ∫φiφj: l δij, except between a tip-loaded cantilever's shapes (docs/model.md §1.4).
            (Shape::Phi(i), Shape::Phi(j)) => gram[i][j],
            _ => unreachable!("shapes are ordered"),
        }
    })
}

/// `Σ R(α_f)·v` of a point given as terms (shape 1), expanded to a sum of monomials.
fn point_position(s: &mut ExprStore, terms: &[Term], frames: &[Angle]) -> Vec<ExprId> {
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for t in terms {
        debug_assert_eq!(t.shape, Shape::One, "a point has only the constant shape");
        let [vx, vy] = t.v;
        if frames[t.frame].is_empty() {
            xs.push((vx, 1.0));
            ys.push((vy, 1.0));
            continue;
        }
        let angle = relative_angle(s, &[], &frames[t.frame]);
        let (cos, sin) = (s.cos(angle), s.sin(angle));
        // R(α)(vx, vy) = (cos α vx − sin α vy, sin α vx + cos α vy).
        let terms = [
            (s.mul2(cos, vx), s.mul2(sin, vy)),
            (s.mul2(sin, vx), s.mul2(cos, vy)),
        ];
        xs.extend([(terms[0].0, 1.0), (terms[0].1, -1.0)]);
        ys.extend([(terms[1].0, 1.0), (terms[1].1, 1.0)]);
    }
    [xs, ys]
        .iter()
        .map(|ops| {
            let sum = s.linear(ops);
            s.expand(sum)
        })
        .collect()
}

/// `∂r/∂ζk` of a position given as terms.
fn jacobian_column(
    s: &mut ExprStore,
    terms: &[Term],
    frames: &[Angle],
    sym: SymId,
    var: ExprId,
) -> Vec<Term> {
    let mut out: Vec<Term> = Vec::new();
    let mut push = |s: &mut ExprStore, t: Term| {
        if t.v.iter().all(|&c| s.as_num(c) == Some(0.0)) {
            return;
        }
        if let Some(e) = out
            .iter_mut()
            .find(|e| e.frame == t.frame && e.shape == t.shape)
        {
            e.v = [s.add2(e.v[0], t.v[0]), s.add2(e.v[1], t.v[1])];
        } else {
            out.push(t);
        }
    };
    for t in terms {
        let dv = [s.diff(t.v[0], sym), s.diff(t.v[1], sym)];
        push(
            s,
            Term {
                frame: t.frame,
                shape: t.shape,
                v: dv,
            },
        );
        if let Some(&(_, c)) = frames[t.frame].iter().find(|(x, _)| *x == var) {
            // ∂/∂ζk R(α)v = (∂α/∂ζk) R(α)·(−v_y, v_x).
            let rot = if c == 1.0 {
                [s.neg(t.v[1]), t.v[0]]
            } else {
                [s.scale(-c, t.v[1]), s.scale(c, t.v[0])]
            };
            push(
                s,
                Term {
                    frame: t.frame,
                    shape: t.shape,
                    v: rot,
                },
            );
        }
    }
    out
}

/// `∫ρ (Σ R(α_a)u_a b_a)·(Σ R(α_b)v_b b_b)`.
fn gram_dot(
    s: &mut ExprStore,
    ja: &[Term],
    jb: &[Term],
    gram: &dyn Fn(Shape, Shape) -> f64,
    frames: &[Angle],
) -> ExprId {
    let mut parts = Vec::new();
    for ta in ja {
        for tb in jb {
            let g = gram(ta.shape, tb.shape);
            if g == 0.0 {
                continue;
            }
            let [ux, uy] = ta.v;
            let [vx, vy] = tb.v;
            let a = s.mul2(ux, vx);
            let b = s.mul2(uy, vy);
            let dot = s.add2(a, b);
            let c = s.mul2(ux, vy);
            let d = s.mul2(uy, vx);
            let cross = s.sub(c, d);
            let rel = relative_angle(s, &frames[ta.frame], &frames[tb.frame]);
            let cos = s.cos(rel);
            let sin = s.sin(rel);
            let cd = s.mul2(cos, dot);
            let sc = s.mul2(sin, cross);
            let e = s.sub(cd, sc);
            parts.push((e, g));
        }
    }
    s.linear(&parts)
}

/// `α_b − α_a` for frames whose angles are linear in the coordinates.
fn relative_angle(s: &mut ExprStore, a: &[(ExprId, f64)], b: &[(ExprId, f64)]) -> ExprId {
    let mut ops: Vec<(ExprId, f64)> = b.to_vec();
    ops.extend(a.iter().map(|&(x, c)| (x, -c)));
    s.linear(&ops)
}

/// `cᵢ = Σⱼ Hᵢⱼ ζ̇ⱼ`, expanded to a polynomial in ζ̇ (quadratic).
fn forces(s: &mut ExprStore, h: &[Vec<ExprId>], zeta_dot: &[ExprId]) -> Vec<ExprId> {
    h.iter()
        .map(|row| {
            let ops: Vec<(ExprId, f64)> = row
                .iter()
                .zip(zeta_dot)
                .map(|(&hij, &v)| (s.mul2(hij, v), 1.0))
                .collect();
            let sum = s.linear(&ops);
            s.expand(sum)
        })
        .collect()
}

/// `Hᵢⱼ = Σₖ ½(∂ₖMᵢⱼ + ∂ⱼMᵢₖ − ∂ᵢMⱼₖ) ζ̇ₖ`.
fn christoffel(
    s: &mut ExprStore,
    dm: &[Vec<Vec<ExprId>>],
    zeta_dot: &[ExprId],
) -> Vec<Vec<ExprId>> {
    let n = zeta_dot.len();
    let mut h = vec![vec![s.zero(); n]; n];
    for i in 0..n {
        for j in 0..n {
            let mut ops = Vec::new();
            for k in 0..n {
                let gamma =
                    s.linear(&[(dm[k][i][j], 0.5), (dm[j][i][k], 0.5), (dm[i][j][k], -0.5)]);
                let p = s.mul2(gamma, zeta_dot[k]);
                ops.push((p, 1.0));
            }
            h[i][j] = s.linear(&ops);
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Base, Link};

    fn fixed(links: Vec<Link>) -> Model {
        Model {
            name: "fixed".into(),
            description: String::new(),
            source: "fixed.toml".into(),
            base: Base {
                kind: BaseKind::Fixed,
                joint_offset: 0.4,
            },
            links,
            max_payload: None,
        }
    }

    fn value(d: &Dynamics, e: ExprId, zeta: &[f64]) -> f64 {
        let mut v = zeta.to_vec();
        v.extend(vec![0.0; zeta.len()]);
        d.store.eval(e, &v)
    }

    #[test]
    fn fixed_base_rigid_rod_with_payload() {
        let link = Link {
            length: 1.5,
            density: 2.0,
            flexural_rigidity: 0.0,
            boundary: Boundary::Rigid,
            modes: 0,
            hub_mass: 3.0,
            next_frame: NextFrame::Undeflected,
            foreshortening: false,
        };
        let d = Dynamics::derive(&fixed(vec![link]));
        assert_eq!(d.names, ["theta1"]);
        // The hub sits on the fixed joint; the rod turns about its end; the payload at l.
        let m0 = value(&d, d.m0[0][0], &[0.3]);
        let cm = value(&d, d.cm[0][0], &[0.3]);
        assert!((m0 - 2.0 * 1.5f64.powi(3) / 3.0).abs() < 1e-14);
        assert!((cm - 1.5 * 1.5).abs() < 1e-14);
    }

    #[test]
    fn fixed_base_cantilever_one_mode() {
        let link = Link {
            length: 2.0,
            density: 1.5,
            flexural_rigidity: 10.0,
            boundary: Boundary::ClampedFree,
            modes: 1,
            hub_mass: 0.0,
            next_frame: NextFrame::Undeflected,
            foreshortening: false,
        };
        let d = Dynamics::derive(&fixed(vec![link]));
        let lm = &d.link_modes[0].modes[0];
        let (q, rho, l) = (0.2, 1.5, 2.0);
        let z = [0.7, q];
        let close = |a: f64, b: f64| (a - b).abs() < 1e-13 * b.abs().max(1.0);
        assert!(close(
            value(&d, d.m0[0][0], &z),
            rho * (l * l * l / 3.0 + q * q * l)
        ));
        assert!(close(value(&d, d.m0[0][1], &z), rho * lm.first_moment));
        assert!(close(value(&d, d.m0[1][1], &z), rho * l));
        // Payload at the deflected tip (l, 2q) in the link frame.
        assert!(close(
            value(&d, d.cm[0][0], &z),
            l * l + lm.tip * lm.tip * q * q
        ));
        assert!(close(value(&d, d.cm[0][1], &z), l * lm.tip));
        assert!(close(value(&d, d.cm[1][1], &z), lm.tip * lm.tip));
        assert_eq!(d.stiffness, vec![0.0, 10.0 * lm.beta.powi(4) * l]);
    }

    #[test]
    fn fixed_base_cantilever_payload_point() {
        let link = Link {
            length: 2.0,
            density: 1.5,
            flexural_rigidity: 10.0,
            boundary: Boundary::ClampedFree,
            modes: 1,
            hub_mass: 0.0,
            next_frame: NextFrame::Undeflected,
            foreshortening: false,
        };
        let d = Dynamics::derive(&fixed(vec![link]));
        let tip = d.link_modes[0].modes[0].tip;
        assert!((tip - 2.0).abs() < 1e-12, "φ(l) = +2 for the first mode");
        let (theta, q, l, l0) = (0.7f64, 0.2, 2.0, 0.4);
        let z = [theta, q];
        let (s, c) = theta.sin_cos();
        let close = |a: f64, b: f64| (a - b).abs() < 1e-13 * b.abs().max(1.0);
        // rp = (l0, 0) + R(θ1)(l, φ(l) q) in the mount's frame.
        let u = tip * q;
        let rp = [l0 + c * l - s * u, s * l + c * u];
        // ∂rp/∂θ1 = R(θ1)(−φ(l) q, l), ∂rp/∂q = R(θ1)(0, φ(l)).
        let jp = [[-s * l - c * u, -s * tip], [c * l - s * u, c * tip]];
        // The canonical expressions (listed in snapshots) and the nested ones (emitted).
        for (position, jacobian) in [
            (&d.payload_position, &d.payload_jacobian),
            (&d.nested.rp, &d.nested.jp),
        ] {
            for axis in 0..2 {
                assert!(close(value(&d, position[axis], &z), rp[axis]));
                for (k, &want) in jp[axis].iter().enumerate() {
                    assert!(
                        close(value(&d, jacobian[axis][k], &z), want),
                        "Jp[{axis}][{k}]"
                    );
                }
            }
        }
        // Cm = Jpᵀ Jp.
        for i in 0..2 {
            for j in 0..2 {
                let jtj = jp[0][i] * jp[0][j] + jp[1][i] * jp[1][j];
                assert!(close(value(&d, d.cm[i][j], &z), jtj), "Cm[{i}][{j}]");
            }
        }
    }
}
