//! Lowering of canonical expressions to a hash-consed program of binary operations, which
//! is common-subexpression elimination: every distinct operation exists once.
//!
//! Sines and cosines of angle sums are built from those of the single joint angles by the
//! addition formulas, so a generated function takes only sin/cos of θ0…θN as input.

use crate::expr::{ExprId, ExprStore, Node, Num, SymId};
use std::collections::HashMap;

/// Index of an operation in a [`Program`].
#[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct OpId(u32);

impl OpId {
    /// Position in the program.
    pub fn index(self) -> usize {
        self.0 as usize
    }
    /// The id of the operation at a position.
    pub fn from_index(i: usize) -> Self {
        OpId(i as u32)
    }
}

/// One operation.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Op {
    /// A constant.
    Const(Num),
    /// Input symbol.
    Input(SymId),
    /// `sin` of joint angle symbol.
    SinInput(SymId),
    /// `cos` of joint angle symbol.
    CosInput(SymId),
    /// `sin` of a computed value (arguments that are not sums of joint angles).
    Sin(OpId),
    /// `cos` of a computed value.
    Cos(OpId),
    /// `a + b`.
    Add(OpId, OpId),
    /// `a − b`.
    Sub(OpId, OpId),
    /// `a · b`.
    Mul(OpId, OpId),
    /// `a / b`.
    Div(OpId, OpId),
    /// `−a`.
    Neg(OpId),
}

/// Operation counts of a program (or of the part reachable from some outputs).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions, subtractions and negations.
    pub adds: usize,
    /// Multiplications and divisions.
    pub muls: usize,
    /// Sine and cosine evaluations (of joint angles or computed values).
    pub trig: usize,
}

impl OpCount {
    /// All operations.
    pub fn total(&self) -> usize {
        self.adds + self.muls + self.trig
    }
}

/// A tip slope as an angle input: marker symbol, terms, and the index in `angles` it precedes.
type SlopeAtom = (SymId, Vec<(ExprId, Num)>, usize);

/// A sum already lowered: its terms, its constant and the operation computing it.
type LoweredSum = (Vec<(ExprId, Num)>, f64, OpId);

/// A program of binary operations shared by a set of outputs.
pub struct Program {
    ops: Vec<Op>,
    memo: HashMap<Op, OpId>,
    lowered: HashMap<ExprId, OpId>,
    angles: Vec<SymId>,
    /// Tip slopes as angles: marker symbol, terms, and the index in `angles` it precedes.
    slopes: Vec<SlopeAtom>,
    /// Sums lowered so far (terms, constant, op), for reuse as partial sums.
    sums: Vec<LoweredSum>,
}

impl Program {
    /// An empty program; `angles` are the symbols whose sin/cos are inputs.
    pub fn new(angles: Vec<SymId>) -> Self {
        Program {
            ops: Vec::new(),
            memo: HashMap::new(),
            lowered: HashMap::new(),
            angles,
            slopes: Vec::new(),
            sums: Vec::new(),
        }
    }

    /// Adds tip slopes as angle inputs: `(marker, expression, i)` with the expression a sum of
    /// modal coordinates that precedes `angles[i]` in the chain; a trig argument containing
    /// the whole sum takes its sine and cosine as the input `marker` (docs/model.md §1.5).
    pub fn with_slopes(mut self, store: &ExprStore, slopes: &[(SymId, ExprId, usize)]) -> Self {
        self.slopes = slopes
            .iter()
            .map(|&(marker, e, before)| {
                let terms = match store.node(e) {
                    Node::Add(k, ts) if k.get() == 0.0 => ts.to_vec(),
                    Node::Sym(_) => vec![(e, num(1.0))],
                    _ => panic!("a tip slope is a sum of modal coordinates"),
                };
                (marker, terms, before)
            })
            .collect();
        self
    }

    /// The operations, children before parents.
    pub fn ops(&self) -> &[Op] {
        &self.ops
    }

    /// The operation behind an id.
    pub fn op(&self, id: OpId) -> &Op {
        &self.ops[id.index()]
    }

    fn intern(&mut self, op: Op) -> OpId {
        if let Some(&id) = self.memo.get(&op) {
            return id;
        }
        let id = OpId(u32::try_from(self.ops.len()).expect("program overflow"));
        self.ops.push(op.clone());
        self.memo.insert(op, id);
        id
    }

    fn constant(&mut self, v: f64) -> OpId {
        self.intern(Op::Const(num(v)))
    }

    fn mul(&mut self, a: OpId, b: OpId) -> OpId {
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Op::Mul(a, b))
    }

    fn add(&mut self, a: OpId, b: OpId) -> OpId {
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Op::Add(a, b))
    }

    /// `c·t`, folding ±1 and keeping a negative constant's sign in the constant.
    fn scaled(&mut self, c: f64, t: OpId) -> OpId {
        if c == 1.0 {
            t
        } else if c == -1.0 {
            self.intern(Op::Neg(t))
        } else {
            let k = self.constant(c);
            // Reuse an existing c·a when t = a·b: (c·a)·b costs no more and may share.
            if let Op::Mul(a, b) = *self.op(t) {
                for (x, y) in [(a, b), (b, a)] {
                    let key = if k <= x { Op::Mul(k, x) } else { Op::Mul(x, k) };
                    if let Some(&ca) = self.memo.get(&key) {
                        return self.mul(ca, y);
                    }
                }
            }
            self.mul(k, t)
        }
    }

    /// Lowers an expression, reusing everything already lowered.
    pub fn lower(&mut self, store: &ExprStore, e: ExprId) -> OpId {
        if let Some(&id) = self.lowered.get(&e) {
            return id;
        }
        let id = match store.node(e) {
            Node::Num(n) => self.constant(n.get()),
            Node::Sym(s) => self.intern(Op::Input(*s)),
            Node::Add(k, ts) => {
                let ts = ts.to_vec();
                let id = self.lower_sum(store, k.get(), &ts);
                self.sums.push((ts, k.get(), id));
                id
            }
            Node::Mul(fs) => {
                let fs = fs.clone();
                let mut num_acc: Option<OpId> = None;
                let mut den_acc: Option<OpId> = None;
                for &(b, e) in fs.iter() {
                    let base = self.lower(store, b);
                    let p = self.power(base, e.unsigned_abs());
                    let slot = if e > 0 { &mut num_acc } else { &mut den_acc };
                    *slot = Some(match *slot {
                        None => p,
                        Some(a) => self.mul(a, p),
                    });
                }
                match (num_acc, den_acc) {
                    (Some(n), None) => n,
                    (Some(n), Some(d)) => self.intern(Op::Div(n, d)),
                    (None, Some(d)) => {
                        let one = self.constant(1.0);
                        self.intern(Op::Div(one, d))
                    }
                    (None, None) => self.constant(1.0),
                }
            }
            Node::Sin(u) => self.trig(store, *u, true),
            Node::Cos(u) => self.trig(store, *u, false),
        };
        self.lowered.insert(e, id);
        id
    }

    /// Lowers `k + Σ cᵢ tᵢ`, starting from the largest sum already lowered whose terms
    /// (or their negations) are a subset of these: shared partial sums become one operation.
    fn lower_sum(&mut self, store: &ExprStore, k: f64, ts: &[(ExprId, Num)]) -> OpId {
        let mut best: Option<(usize, f64)> = None;
        let mut best_len = 1;
        for (i, (sub, sk, _)) in self.sums.iter().enumerate() {
            if sub.len() <= best_len || sub.len() > ts.len() {
                continue;
            }
            for sign in [1.0, -1.0] {
                if *sk != 0.0 && *sk * sign != k {
                    continue;
                }
                let contained = sub.iter().all(|(t, c)| {
                    ts.binary_search_by_key(t, |(x, _)| *x)
                        .is_ok_and(|p| ts[p].1.get() == c.get() * sign)
                });
                if contained {
                    best = Some((i, sign));
                    best_len = sub.len();
                    break;
                }
            }
        }
        let (mut rest, rest_k, base) = match best {
            Some((i, sign)) => {
                let (sub, sk, op) = self.sums[i].clone();
                let rest: Vec<(ExprId, Num)> = ts
                    .iter()
                    .filter(|(t, _)| sub.binary_search_by_key(t, |(x, _)| *x).is_err())
                    .copied()
                    .collect();
                (rest, k - sk * sign, Some((op, sign)))
            }
            None => (ts.to_vec(), k, None),
        };
        let lowered: Vec<(OpId, f64)> = rest
            .drain(..)
            .map(|(t, c)| (self.lower(store, t), c.get()))
            .collect();
        let mut terms: Vec<(OpId, f64)> = Vec::new();
        if let Some((op, sign)) = base {
            terms.push((op, sign));
        }
        terms.extend(lowered);
        if rest_k != 0.0 {
            let kk = self.constant(rest_k.abs());
            terms.push((kk, rest_k.signum()));
        }
        // Start from a positive term so the chain is made of additions and subtractions.
        let first = terms.iter().position(|&(_, c)| c > 0.0);
        let mut acc = first.map(|i| self.scaled(terms[i].1, terms[i].0));
        for (i, &(t, c)) in terms.iter().enumerate() {
            if Some(i) == first {
                continue;
            }
            acc = Some(match acc {
                None => self.scaled(c, t),
                Some(a) if c > 0.0 => {
                    let term = self.scaled(c, t);
                    self.add(a, term)
                }
                Some(a) => {
                    let term = self.scaled(-c, t);
                    self.intern(Op::Sub(a, term))
                }
            });
        }
        acc.expect("a sum has terms")
    }

    fn power(&mut self, base: OpId, n: u32) -> OpId {
        match n {
            1 => base,
            _ => {
                let half = self.power(base, n / 2);
                let sq = self.mul(half, half);
                if n % 2 == 1 {
                    self.mul(sq, base)
                } else {
                    sq
                }
            }
        }
    }

    /// sin or cos of `arg`; a sum of joint angles with unit coefficients uses the addition
    /// formulas, splitting off the last angle so that nested sums are shared.
    fn trig(&mut self, store: &ExprStore, arg: ExprId, sine: bool) -> OpId {
        if let Some(angles) = self.angle_sum(store, arg) {
            return self.trig_of_angles(&angles, sine);
        }
        let a = self.lower(store, arg);
        self.intern(if sine { Op::Sin(a) } else { Op::Cos(a) })
    }

    /// The angles and whole tip slopes an argument sums, in chain order (each slope before
    /// the joint angle it turns), or `None` when it is not such a sum.
    fn angle_sum(&self, store: &ExprStore, arg: ExprId) -> Option<Vec<SymId>> {
        match store.node(arg) {
            Node::Sym(s) if self.angles.contains(s) => Some(vec![*s]),
            Node::Add(k, ts) if k.get() == 0.0 => {
                let mut atoms: Vec<(usize, SymId)> = Vec::new();
                let mut rest: Vec<(ExprId, Num)> = Vec::new();
                for &(t, c) in ts.iter() {
                    match store.node(t) {
                        Node::Sym(s) if c.get() == 1.0 && self.angles.contains(s) => {
                            let k = self.angles.iter().position(|a| a == s).expect("angle");
                            atoms.push((2 * k + 1, *s));
                        }
                        _ => rest.push((t, c)),
                    }
                }
                for (marker, terms, before) in &self.slopes {
                    if terms.iter().all(|t| rest.contains(t)) {
                        rest.retain(|t| !terms.contains(t));
                        atoms.push((2 * before, *marker));
                    }
                }
                if !rest.is_empty() {
                    return None;
                }
                atoms.sort_by_key(|&(key, _)| key);
                Some(atoms.into_iter().map(|(_, s)| s).collect())
            }
            _ => None,
        }
    }

    fn trig_of_angles(&mut self, angles: &[SymId], sine: bool) -> OpId {
        match angles {
            [a] => self.intern(if sine {
                Op::SinInput(*a)
            } else {
                Op::CosInput(*a)
            }),
            [rest @ .., last] => {
                let (sr, cr) = (
                    self.trig_of_angles(rest, true),
                    self.trig_of_angles(rest, false),
                );
                let (sl, cl) = (
                    self.trig_of_angles(&[*last], true),
                    self.trig_of_angles(&[*last], false),
                );
                if sine {
                    let a = self.mul(sr, cl);
                    let b = self.mul(cr, sl);
                    self.add(a, b)
                } else {
                    let a = self.mul(cr, cl);
                    let b = self.mul(sr, sl);
                    self.intern(Op::Sub(a, b))
                }
            }
            [] => unreachable!("empty angle sum"),
        }
    }

    /// Operations reachable from `outputs`, in program order.
    pub fn reachable(&self, outputs: &[OpId]) -> Vec<bool> {
        let mut live = vec![false; self.ops.len()];
        let mut stack: Vec<OpId> = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if live[id.index()] {
                continue;
            }
            live[id.index()] = true;
            stack.extend(self.children(id));
        }
        live
    }

    /// Operands of an operation.
    pub fn children(&self, id: OpId) -> Vec<OpId> {
        match self.op(id) {
            Op::Const(_) | Op::Input(_) | Op::SinInput(_) | Op::CosInput(_) => vec![],
            Op::Sin(a) | Op::Cos(a) | Op::Neg(a) => vec![*a],
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => vec![*a, *b],
        }
    }

    /// Operation counts of what `outputs` need; sin/cos of joint angles count once per angle
    /// (one `sin_cos` each gives both).
    pub fn count(&self, outputs: &[OpId]) -> OpCount {
        let live = self.reachable(outputs);
        let mut c = OpCount::default();
        let mut angles_used: Vec<SymId> = Vec::new();
        for (i, op) in self.ops.iter().enumerate() {
            if !live[i] {
                continue;
            }
            match op {
                Op::Add(..) | Op::Sub(..) | Op::Neg(_) => c.adds += 1,
                Op::Mul(..) | Op::Div(..) => c.muls += 1,
                Op::Sin(_) | Op::Cos(_) => c.trig += 1,
                Op::SinInput(a) | Op::CosInput(a) => {
                    if !angles_used.contains(a) {
                        angles_used.push(*a);
                    }
                }
                Op::Const(_) | Op::Input(_) => {}
            }
        }
        c.trig += angles_used.len();
        c
    }

    /// Numerical value of an operation (for tests of the lowering).
    pub fn eval(&self, id: OpId, values: &[f64]) -> f64 {
        let v = |o: OpId| self.eval(o, values);
        match self.op(id) {
            Op::Const(n) => n.get(),
            Op::Input(s) => values[s.index()],
            Op::SinInput(s) => values[s.index()].sin(),
            Op::CosInput(s) => values[s.index()].cos(),
            Op::Sin(a) => v(*a).sin(),
            Op::Cos(a) => v(*a).cos(),
            Op::Add(a, b) => v(*a) + v(*b),
            Op::Sub(a, b) => v(*a) - v(*b),
            Op::Mul(a, b) => v(*a) * v(*b),
            Op::Div(a, b) => v(*a) / v(*b),
            Op::Neg(a) => -v(*a),
        }
    }
}

fn num(v: f64) -> Num {
    // Constants come from canonical expressions, which are finite.
    crate::expr::num(v)
}
