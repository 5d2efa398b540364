//! Hash-consed expression store: every structurally equal expression has one [`ExprId`].
//!
//! Nodes are kept in canonical form as they are built, so simplification happens at
//! construction: constants fold, sums collect like terms, products collect powers,
//! operands are sorted by id, and `c·sin²u + c·cos²u` becomes `c`.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;

/// Index of a node in an [`ExprStore`]. Children always have smaller ids than parents.
#[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct ExprId(u32);

impl ExprId {
    /// Position of the node in the store's arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Index of a symbol (a free variable) in an [`ExprStore`].
#[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct SymId(u32);

impl SymId {
    /// Position of the symbol in the order it was declared.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An `f64` compared and hashed by its bits, with `-0.0` normalised to `0.0`.
#[derive(Copy, Clone, Debug)]
pub struct Num(f64);

impl Num {
    fn new(v: f64) -> Self {
        assert!(
            v.is_finite(),
            "non-finite constant {v} in a symbolic expression"
        );
        Num(if v == 0.0 { 0.0 } else { v })
    }
    /// The value.
    pub fn get(self) -> f64 {
        self.0
    }
}

impl PartialEq for Num {
    fn eq(&self, other: &Self) -> bool {
        self.0.to_bits() == other.0.to_bits()
    }
}
impl Eq for Num {}
impl std::hash::Hash for Num {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.0.to_bits().hash(state);
    }
}

/// A constant for a node (finite, `-0.0` normalised).
pub fn num(v: f64) -> Num {
    Num::new(v)
}

/// One canonical node.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Node {
    /// A constant.
    Num(Num),
    /// A free variable.
    Sym(SymId),
    /// `constant + Σ coef·term`; terms are coefficient-free (never `Num` or `Add`), sorted by id.
    Add(Num, Box<[(ExprId, Num)]>),
    /// `Π base^exp`; bases are never `Num` or `Mul`, sorted by id, exponents nonzero.
    Mul(Box<[(ExprId, i32)]>),
    /// `sin(arg)`.
    Sin(ExprId),
    /// `cos(arg)`.
    Cos(ExprId),
}

/// The arena of nodes with its hash-consing memo.
#[derive(Default)]
pub struct ExprStore {
    nodes: Vec<Node>,
    /// Bit k set when the node depends on symbol k (symbols beyond 127 share bit 127).
    deps: Vec<u128>,
    memo: HashMap<Node, ExprId>,
    symbols: Vec<String>,
    diff_memo: HashMap<(ExprId, SymId), ExprId>,
    horner_memo: HashMap<(ExprId, u128), ExprId>,
    horner_preferred: u128,
}

impl ExprStore {
    /// An empty store.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes created so far.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node has been created.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, id: ExprId) -> &Node {
        &self.nodes[id.index()]
    }

    /// Declares a new symbol and returns its expression.
    pub fn symbol(&mut self, name: &str) -> ExprId {
        let sym = SymId(self.symbols.len() as u32);
        self.symbols.push(name.to_string());
        self.intern(Node::Sym(sym))
    }

    /// Name of a symbol.
    pub fn symbol_name(&self, sym: SymId) -> &str {
        &self.symbols[sym.index()]
    }

    /// Number of declared symbols.
    pub fn symbol_count(&self) -> usize {
        self.symbols.len()
    }

    /// The symbol behind an expression, if it is one.
    pub fn as_symbol(&self, id: ExprId) -> Option<SymId> {
        match self.node(id) {
            Node::Sym(s) => Some(*s),
            _ => None,
        }
    }

    /// The constant behind an expression, if it is one.
    pub fn as_num(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Num(n) => Some(n.get()),
            _ => None,
        }
    }

    /// True when the expression may depend on the symbol.
    pub fn depends_on(&self, id: ExprId, sym: SymId) -> bool {
        self.deps[id.index()] & sym_bit(sym) != 0
    }

    fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let deps = match &node {
            Node::Num(_) => 0,
            Node::Sym(s) => sym_bit(*s),
            Node::Add(_, terms) => terms.iter().fold(0, |d, (t, _)| d | self.deps[t.index()]),
            Node::Mul(factors) => factors.iter().fold(0, |d, (b, _)| d | self.deps[b.index()]),
            Node::Sin(a) | Node::Cos(a) => self.deps[a.index()],
        };
        let id = ExprId(u32::try_from(self.nodes.len()).expect("expression store overflow"));
        self.nodes.push(node.clone());
        self.deps.push(deps);
        self.memo.insert(node, id);
        id
    }

    /// A constant.
    pub fn num(&mut self, v: f64) -> ExprId {
        self.intern(Node::Num(Num::new(v)))
    }

    /// Zero.
    pub fn zero(&mut self) -> ExprId {
        self.num(0.0)
    }

    /// Sum of expressions, with like terms collected.
    pub fn add(&mut self, operands: &[ExprId]) -> ExprId {
        let scaled: Vec<(ExprId, f64)> = operands.iter().map(|&o| (o, 1.0)).collect();
        self.linear(&scaled)
    }

    /// `a + b`.
    pub fn add2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.add(&[a, b])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.linear(&[(a, 1.0), (b, -1.0)])
    }

    /// `c·a`.
    pub fn scale(&mut self, c: f64, a: ExprId) -> ExprId {
        self.linear(&[(a, c)])
    }

    /// `−a`.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        self.scale(-1.0, a)
    }

    /// Linear combination `Σ cᵢ·eᵢ` in canonical form.
    pub fn linear(&mut self, operands: &[(ExprId, f64)]) -> ExprId {
        let mut constant = 0.0;
        let mut terms: BTreeMap<ExprId, f64> = BTreeMap::new();
        for &(op, c) in operands {
            if c == 0.0 {
                continue;
            }
            match self.node(op).clone() {
                Node::Num(n) => constant += c * n.get(),
                Node::Add(k, ts) => {
                    constant += c * k.get();
                    for (t, tc) in ts.iter() {
                        *terms.entry(*t).or_insert(0.0) += c * tc.get();
                    }
                }
                _ => *terms.entry(op).or_insert(0.0) += c,
            }
        }
        terms.retain(|_, c| *c != 0.0);
        constant += self.pythagoras(&mut terms);
        self.make_add(constant, terms)
    }

    fn make_add(&mut self, constant: f64, terms: BTreeMap<ExprId, f64>) -> ExprId {
        if terms.is_empty() {
            return self.num(constant);
        }
        if constant == 0.0 && terms.len() == 1 {
            let (&t, &c) = terms.iter().next().expect("one term");
            if c == 1.0 {
                return t;
            }
        }
        let terms: Box<[(ExprId, Num)]> =
            terms.into_iter().map(|(t, c)| (t, Num::new(c))).collect();
        self.intern(Node::Add(Num::new(constant), terms))
    }

    /// Replaces `c·R·sin²u + c·R·cos²u` by `c·R` among collected terms; returns the
    /// constant this produces (when `R = 1`).
    fn pythagoras(&mut self, terms: &mut BTreeMap<ExprId, f64>) -> f64 {
        let mut constant = 0.0;
        loop {
            let mut found = None;
            'search: for (&t, &c) in terms.iter() {
                for (base, exp) in self.factors(t) {
                    let Node::Sin(arg) = *self.node(base) else {
                        continue;
                    };
                    if exp < 2 {
                        continue;
                    }
                    let Some(cos) = self.memo.get(&Node::Cos(arg)).copied() else {
                        continue;
                    };
                    let mut rest = self.factors(t);
                    bump(&mut rest, base, -2);
                    let mut partner = rest.clone();
                    bump(&mut partner, cos, 2);
                    let Some(partner) = self.lookup_monomial(&partner) else {
                        continue;
                    };
                    if terms.get(&partner) == Some(&c) {
                        found = Some((t, partner, rest, c));
                        break 'search;
                    }
                }
            }
            let Some((t, partner, rest, c)) = found else {
                return constant;
            };
            terms.remove(&t);
            terms.remove(&partner);
            let r = self.monomial(rest);
            match self.node(r).clone() {
                Node::Num(n) => constant += c * n.get(),
                Node::Add(k, ts) => {
                    constant += c * k.get();
                    for (tt, tc) in ts.iter() {
                        *terms.entry(*tt).or_insert(0.0) += c * tc.get();
                    }
                }
                _ => *terms.entry(r).or_insert(0.0) += c,
            }
            terms.retain(|_, c| *c != 0.0);
        }
    }

    /// Factors of a coefficient-free term as (base, exponent) pairs.
    fn factors(&self, t: ExprId) -> Vec<(ExprId, i32)> {
        match self.node(t) {
            Node::Mul(fs) => fs.to_vec(),
            _ => vec![(t, 1)],
        }
    }

    fn lookup_monomial(&self, factors: &[(ExprId, i32)]) -> Option<ExprId> {
        match factors {
            [] => None,
            [(b, 1)] => Some(*b),
            _ => self.memo.get(&Node::Mul(factors.into())).copied(),
        }
    }

    fn monomial(&mut self, factors: Vec<(ExprId, i32)>) -> ExprId {
        match factors.as_slice() {
            [] => self.num(1.0),
            [(b, 1)] => *b,
            _ => self.intern(Node::Mul(factors.into())),
        }
    }

    /// Product of expressions, with powers collected; a constant factor distributes over a sum.
    pub fn mul(&mut self, operands: &[ExprId]) -> ExprId {
        let powered: Vec<(ExprId, i32)> = operands.iter().map(|&o| (o, 1)).collect();
        self.product(&powered)
    }

    /// `a·b`.
    pub fn mul2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.mul(&[a, b])
    }

    /// `a^n`.
    pub fn pow(&mut self, a: ExprId, n: i32) -> ExprId {
        self.product(&[(a, n)])
    }

    /// `Π eᵢ^nᵢ` in canonical form.
    pub fn product(&mut self, operands: &[(ExprId, i32)]) -> ExprId {
        let mut coef = 1.0;
        let mut bases: BTreeMap<ExprId, i32> = BTreeMap::new();
        for &(op, n) in operands {
            if n == 0 {
                continue;
            }
            match self.node(op).clone() {
                Node::Num(v) => coef *= v.get().powi(n),
                Node::Mul(fs) => {
                    for (b, e) in fs.iter() {
                        *bases.entry(*b).or_insert(0) += e * n;
                    }
                }
                Node::Add(k, ts) if k.get() == 0.0 && ts.len() == 1 => {
                    let (t, c) = ts[0];
                    coef *= c.get().powi(n);
                    for (b, e) in self.factors(t) {
                        *bases.entry(b).or_insert(0) += e * n;
                    }
                }
                _ => *bases.entry(op).or_insert(0) += n,
            }
        }
        if coef == 0.0 {
            return self.zero();
        }
        let factors: Vec<(ExprId, i32)> = bases.into_iter().filter(|&(_, e)| e != 0).collect();
        // A lone sum raised to the first power absorbs the coefficient (c·(a+b) = c·a + c·b).
        if let [(b, 1)] = factors.as_slice() {
            let b = *b;
            return if coef == 1.0 {
                b
            } else {
                self.linear(&[(b, coef)])
            };
        }
        let mono = self.monomial(factors);
        if coef == 1.0 {
            mono
        } else {
            self.linear(&[(mono, coef)])
        }
    }

    /// `sin(a)`, folded for constants and odd in a negated argument.
    pub fn sin(&mut self, a: ExprId) -> ExprId {
        if let Some(v) = self.as_num(a) {
            return self.num(v.sin());
        }
        if self.leading_negative(a) {
            let na = self.neg(a);
            let s = self.intern(Node::Sin(na));
            return self.neg(s);
        }
        self.intern(Node::Sin(a))
    }

    /// `cos(a)`, folded for constants and even in a negated argument.
    pub fn cos(&mut self, a: ExprId) -> ExprId {
        if let Some(v) = self.as_num(a) {
            return self.num(v.cos());
        }
        if self.leading_negative(a) {
            let na = self.neg(a);
            return self.intern(Node::Cos(na));
        }
        self.intern(Node::Cos(a))
    }

    fn leading_negative(&self, a: ExprId) -> bool {
        match self.node(a) {
            Node::Add(_, ts) => ts[0].1.get() < 0.0,
            _ => false,
        }
    }

    /// Fully distributes products over sums, giving a sum of monomials.
    pub fn expand(&mut self, a: ExprId) -> ExprId {
        match self.node(a).clone() {
            Node::Num(_) | Node::Sym(_) | Node::Sin(_) | Node::Cos(_) => a,
            Node::Add(k, ts) => {
                let mut ops = vec![(self.num(k.get()), 1.0)];
                for (t, c) in ts.iter() {
                    let e = self.expand(*t);
                    ops.push((e, c.get()));
                }
                self.linear(&ops)
            }
            Node::Mul(fs) => {
                let mut acc = self.num(1.0);
                for (b, e) in fs.iter() {
                    let be = self.expand(*b);
                    for _ in 0..e.unsigned_abs() {
                        acc = if *e > 0 {
                            self.distribute(acc, be)
                        } else {
                            let inv = self.pow(be, -1);
                            self.distribute(acc, inv)
                        };
                    }
                }
                acc
            }
        }
    }

    fn terms_of(&self, a: ExprId) -> (f64, Vec<(ExprId, f64)>) {
        match self.node(a) {
            Node::Num(n) => (n.get(), vec![]),
            Node::Add(k, ts) => (k.get(), ts.iter().map(|(t, c)| (*t, c.get())).collect()),
            _ => (0.0, vec![(a, 1.0)]),
        }
    }

    fn distribute(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let (ka, ta) = self.terms_of(a);
        let (kb, tb) = self.terms_of(b);
        let mut ops: Vec<(ExprId, f64)> = Vec::with_capacity((ta.len() + 1) * (tb.len() + 1));
        let one = self.num(1.0);
        let ta: Vec<(ExprId, f64)> = std::iter::once((one, ka)).chain(ta).collect();
        let tb: Vec<(ExprId, f64)> = std::iter::once((one, kb)).chain(tb).collect();
        for &(x, cx) in &ta {
            for &(y, cy) in &tb {
                if cx * cy != 0.0 {
                    let p = self.mul2(x, y);
                    ops.push((p, cx * cy));
                }
            }
        }
        self.linear(&ops)
    }

    /// Rewrites a sum of monomials in nested (multivariate Horner) form: the factor shared by
    /// most terms is pulled out, `f·Q + R`, recursively, with `Q` sign-normalised so that equal
    /// quotients in different entries are one node. Value-preserving; fewer multiplications.
    pub fn horner(&mut self, e: ExprId) -> ExprId {
        if let Some(&h) = self.horner_memo.get(&(e, self.horner_preferred)) {
            return h;
        }
        let h = match self.node(e).clone() {
            Node::Num(_) | Node::Sym(_) | Node::Sin(_) | Node::Cos(_) => e,
            Node::Mul(fs) => {
                let fs: Vec<(ExprId, i32)> = fs.iter().map(|&(b, x)| (self.horner(b), x)).collect();
                self.product(&fs)
            }
            Node::Add(k, ts) => {
                let terms: Vec<(ExprId, f64)> = ts.iter().map(|(t, c)| (*t, c.get())).collect();
                self.horner_sum(k.get(), &terms)
            }
        };
        self.horner_memo.insert((e, self.horner_preferred), h);
        h
    }

    /// Symbols that [`ExprStore::horner`] factors out before anything else (then trig factors).
    pub fn set_horner_preferred(&mut self, symbols: &[SymId]) {
        self.horner_preferred = symbols.iter().fold(0, |m, &s| m | sym_bit(s));
    }

    fn horner_sum(&mut self, constant: f64, terms: &[(ExprId, f64)]) -> ExprId {
        // A sum whose coefficients are all ±c is c·(Σ ±t): one multiplication instead of many.
        let c = terms.first().map_or(1.0, |t| t.1.abs());
        if terms.len() >= 2
            && c != 1.0
            && terms.iter().all(|t| t.1.abs() == c)
            && (constant == 0.0 || constant.abs() == c)
        {
            let unit: Vec<(ExprId, f64)> = terms.iter().map(|&(t, x)| (t, x / c)).collect();
            let inner = self.horner_sum(constant / c, &unit);
            // Kept as one scaled term even when `inner` is a sum (nested forms only).
            return if matches!(self.node(inner), Node::Add(..)) {
                self.intern(Node::Add(Num::new(0.0), Box::new([(inner, Num::new(c))])))
            } else {
                self.linear(&[(inner, c)])
            };
        }
        // Count in how many terms each base occurs; pick the most shared (ties: lowest id).
        let mut counts: BTreeMap<ExprId, usize> = BTreeMap::new();
        for &(t, _) in terms {
            for (b, x) in self.factors(t) {
                if x > 0 {
                    *counts.entry(b).or_insert(0) += 1;
                }
            }
        }
        // Trigonometric factors first: their quotients are linear forms in the modal
        // coordinates that recur, scaled, across entries.
        let rank = |s: &Self, b: ExprId| match s.node(b) {
            Node::Sym(x) if s.horner_preferred & sym_bit(*x) != 0 => 2,
            Node::Sin(_) | Node::Cos(_) => 1,
            _ => 0,
        };
        let best = counts.iter().filter(|&(_, &c)| c >= 2).max_by(|a, b| {
            (rank(self, *a.0), a.1)
                .cmp(&(rank(self, *b.0), b.1))
                .then(b.0.cmp(a.0))
        });
        let Some((&base, _)) = best else {
            let k = self.num(constant);
            let mut ops = vec![(k, 1.0)];
            for &(t, c) in terms {
                let h = self.horner(t);
                ops.push((h, c));
            }
            return self.linear(&ops);
        };
        let mut quotient = Vec::new();
        let mut rest = Vec::new();
        for &(t, c) in terms {
            let mut f = self.factors(t);
            if f.iter().any(|&(b, x)| b == base && x > 0) {
                bump(&mut f, base, -1);
                let q = self.monomial(f);
                quotient.push((q, c));
            } else {
                rest.push((t, c));
            }
        }
        let sign = if quotient[0].1 < 0.0 { -1.0 } else { 1.0 };
        for q in &mut quotient {
            q.1 *= sign;
        }
        let (qk, qt) = split_constant(self, &quotient);
        let q = self.horner_sum(qk, &qt);
        let r = self.horner_sum(constant, &rest);
        let fq = self.mul2(base, q);
        self.linear(&[(fq, sign), (r, 1.0)])
    }

    /// Exact partial derivative `∂a/∂s`.
    pub fn diff(&mut self, a: ExprId, s: SymId) -> ExprId {
        if !self.depends_on(a, s) {
            return self.zero();
        }
        if let Some(&d) = self.diff_memo.get(&(a, s)) {
            return d;
        }
        let d = match self.node(a).clone() {
            Node::Num(_) => self.zero(),
            Node::Sym(t) => self.num(if t == s { 1.0 } else { 0.0 }),
            Node::Add(_, ts) => {
                let mut ops = Vec::with_capacity(ts.len());
                for (t, c) in ts.iter() {
                    let dt = self.diff(*t, s);
                    ops.push((dt, c.get()));
                }
                self.linear(&ops)
            }
            Node::Mul(fs) => {
                let mut ops = Vec::new();
                for (i, &(b, e)) in fs.iter().enumerate() {
                    let db = self.diff(b, s);
                    if self.as_num(db) == Some(0.0) {
                        continue;
                    }
                    let mut factors: Vec<(ExprId, i32)> = fs.to_vec();
                    factors[i].1 = e - 1;
                    factors.push((db, 1));
                    let p = self.product(&factors);
                    ops.push((p, f64::from(e)));
                }
                self.linear(&ops)
            }
            Node::Sin(u) => {
                let du = self.diff(u, s);
                let c = self.cos(u);
                self.mul2(c, du)
            }
            Node::Cos(u) => {
                let du = self.diff(u, s);
                let sn = self.sin(u);
                let p = self.mul2(sn, du);
                self.neg(p)
            }
        };
        self.diff_memo.insert((a, s), d);
        d
    }

    /// Numerical value with the symbols set to `values` (indexed by [`SymId`]).
    pub fn eval(&self, a: ExprId, values: &[f64]) -> f64 {
        let mut cache = vec![None; a.index() + 1];
        self.eval_cached(a, values, &mut cache)
    }

    /// Numerical value, reusing a cache indexed by node id (for many outputs at one point).
    pub fn eval_cached(&self, a: ExprId, values: &[f64], cache: &mut Vec<Option<f64>>) -> f64 {
        if cache.len() <= a.index() {
            cache.resize(a.index() + 1, None);
        }
        if let Some(v) = cache[a.index()] {
            return v;
        }
        let v = match self.node(a) {
            Node::Num(n) => n.get(),
            Node::Sym(s) => values[s.index()],
            Node::Add(k, ts) => {
                let ts = ts.clone();
                ts.iter().fold(k.get(), |acc, (t, c)| {
                    acc + c.get() * self.eval_cached(*t, values, cache)
                })
            }
            Node::Mul(fs) => {
                let fs = fs.clone();
                fs.iter().fold(1.0, |acc, (b, e)| {
                    acc * self.eval_cached(*b, values, cache).powi(*e)
                })
            }
            Node::Sin(u) => self.eval_cached(*u, values, cache).sin(),
            Node::Cos(u) => self.eval_cached(*u, values, cache).cos(),
        };
        cache[a.index()] = Some(v);
        v
    }

    /// Compact infix rendering, stable across runs (used by snapshot listings).
    pub fn display(&self, a: ExprId) -> String {
        let mut out = String::new();
        self.write_expr(a, &mut out, false);
        out
    }

    fn write_expr(&self, a: ExprId, out: &mut String, in_product: bool) {
        match self.node(a) {
            Node::Num(n) => {
                let _ = write!(out, "{}", fmt_num(n.get()));
            }
            Node::Sym(s) => out.push_str(self.symbol_name(*s)),
            Node::Add(k, ts) => {
                if in_product {
                    out.push('(');
                }
                let mut first = true;
                if k.get() != 0.0 {
                    let _ = write!(out, "{}", fmt_num(k.get()));
                    first = false;
                }
                for (t, c) in ts.iter() {
                    let c = c.get();
                    if first {
                        if c < 0.0 {
                            out.push('-');
                        }
                    } else {
                        out.push_str(if c < 0.0 { " - " } else { " + " });
                    }
                    first = false;
                    if c.abs() != 1.0 {
                        let _ = write!(out, "{}*", fmt_num(c.abs()));
                    }
                    self.write_expr(*t, out, true);
                }
                if in_product {
                    out.push(')');
                }
            }
            Node::Mul(fs) => {
                for (i, (b, e)) in fs.iter().enumerate() {
                    if i > 0 {
                        out.push('*');
                    }
                    self.write_expr(*b, out, true);
                    if *e != 1 {
                        let _ = write!(out, "^{e}");
                    }
                }
            }
            Node::Sin(u) => {
                out.push_str("sin(");
                self.write_expr(*u, out, false);
                out.push(')');
            }
            Node::Cos(u) => {
                out.push_str("cos(");
                self.write_expr(*u, out, false);
                out.push(')');
            }
        }
    }
}

/// Separates constant terms (monomial `1`) from a term list.
fn split_constant(s: &ExprStore, terms: &[(ExprId, f64)]) -> (f64, Vec<(ExprId, f64)>) {
    let mut k = 0.0;
    let mut rest = Vec::new();
    for &(t, c) in terms {
        match s.as_num(t) {
            Some(v) => k += c * v,
            None => rest.push((t, c)),
        }
    }
    (k, rest)
}

fn sym_bit(s: SymId) -> u128 {
    1u128 << s.index().min(127)
}

fn bump(factors: &mut Vec<(ExprId, i32)>, base: ExprId, by: i32) {
    match factors.binary_search_by_key(&base, |&(b, _)| b) {
        Ok(i) => {
            factors[i].1 += by;
            if factors[i].1 == 0 {
                factors.remove(i);
            }
        }
        Err(i) => factors.insert(i, (base, by)),
    }
}

/// Shortest round-trip decimal form of a constant.
pub fn fmt_num(v: f64) -> String {
    format!("{v:?}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_consing_identifies_equal_expressions() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let y = s.symbol("y");
        let a = s.add2(x, y);
        let b = s.add2(y, x);
        assert_eq!(a, b);
        let p = s.mul2(x, y);
        let q = s.mul2(y, x);
        assert_eq!(p, q);
    }

    #[test]
    fn laws() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let zero = s.zero();
        let one = s.num(1.0);
        assert_eq!(s.mul2(x, zero), zero);
        assert_eq!(s.mul2(x, one), x);
        assert_eq!(s.add2(x, zero), x);
        assert_eq!(s.sub(x, x), zero);
        let xx = s.mul2(x, x);
        assert_eq!(s.pow(x, 2), xx);
        let two = s.num(2.0);
        let three = s.num(3.0);
        assert_eq!(s.add2(two, three), s.num(5.0));
        let x2 = s.scale(2.0, x);
        assert_eq!(s.add2(x, x), x2);
        let inv = s.pow(x, -1);
        assert_eq!(s.mul2(x, inv), one);
    }

    #[test]
    fn pythagoras_in_sums() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let y = s.symbol("y");
        let sx = s.sin(x);
        let cx = s.cos(x);
        let s2 = s.pow(sx, 2);
        let c2 = s.pow(cx, 2);
        let a = s.mul(&[s2, y]);
        let b = s.mul(&[c2, y]);
        let a3 = s.scale(3.0, a);
        let b3 = s.scale(3.0, b);
        let sum = s.add(&[a3, b3]);
        assert_eq!(sum, s.scale(3.0, y));
        let one_sum = s.add(&[s2, c2]);
        assert_eq!(s.as_num(one_sum), Some(1.0));
    }

    #[test]
    fn derivatives() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let sx = s.as_symbol(x).unwrap();
        let sinx = s.sin(x);
        let f = s.mul2(x, sinx);
        let df = s.diff(f, sx);
        let cosx = s.cos(x);
        let xcos = s.mul2(x, cosx);
        let expected = s.add2(sinx, xcos);
        assert_eq!(df, expected);
        let cube = s.pow(x, 3);
        let d = s.diff(cube, sx);
        let x2 = s.pow(x, 2);
        assert_eq!(d, s.scale(3.0, x2));
    }

    #[test]
    fn odd_and_even_trig() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let nx = s.neg(x);
        let a = s.sin(nx);
        let sx = s.sin(x);
        assert_eq!(a, s.neg(sx));
        let c = s.cos(nx);
        assert_eq!(c, s.cos(x));
    }

    #[test]
    fn expansion_collects_terms() {
        let mut s = ExprStore::new();
        let x = s.symbol("x");
        let y = s.symbol("y");
        let a = s.add2(x, y);
        let b = s.sub(x, y);
        let p = s.mul2(a, b);
        let e = s.expand(p);
        let x2 = s.pow(x, 2);
        let y2 = s.pow(y, 2);
        assert_eq!(e, s.sub(x2, y2));
    }
}
