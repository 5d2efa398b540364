//! Property tests of the symbolic engine on random expressions: canonical construction,
//! expansion, Horner nesting and CSE lowering all evaluate to the value of the plain tree;
//! derivatives match central differences; equal trees are one node.

use flexarm_codegen::cse::Program;
use flexarm_codegen::expr::{ExprId, ExprStore, SymId};
use proptest::prelude::*;

/// A plain expression tree, evaluated directly as the reference.
#[derive(Clone, Debug)]
enum Tree {
    Const(f64),
    Var(usize),
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Pow(Box<Tree>, i32),
    Sin(Box<Tree>),
    Cos(Box<Tree>),
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        (-3.0f64..3.0).prop_map(Tree::Const),
        (0usize..3).prop_map(Tree::Var)
    ];
    leaf.prop_recursive(5, 40, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Sub(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Mul(Box::new(a), Box::new(b))),
            (inner.clone(), 2i32..4).prop_map(|(a, n)| Tree::Pow(Box::new(a), n)),
            inner.clone().prop_map(|a| Tree::Sin(Box::new(a))),
            inner.prop_map(|a| Tree::Cos(Box::new(a))),
        ]
    })
}

fn eval(t: &Tree, x: &[f64]) -> f64 {
    match t {
        Tree::Const(c) => *c,
        Tree::Var(i) => x[*i],
        Tree::Add(a, b) => eval(a, x) + eval(b, x),
        Tree::Sub(a, b) => eval(a, x) - eval(b, x),
        Tree::Mul(a, b) => eval(a, x) * eval(b, x),
        Tree::Pow(a, n) => eval(a, x).powi(*n),
        Tree::Sin(a) => eval(a, x).sin(),
        Tree::Cos(a) => eval(a, x).cos(),
    }
}

/// Magnitude of the terms, for a tolerance that follows cancellation in sums.
fn scale(t: &Tree, x: &[f64]) -> f64 {
    match t {
        Tree::Const(c) => c.abs(),
        Tree::Var(i) => x[*i].abs(),
        Tree::Add(a, b) | Tree::Sub(a, b) => scale(a, x) + scale(b, x),
        Tree::Mul(a, b) => scale(a, x) * scale(b, x),
        Tree::Pow(a, n) => scale(a, x).powi(*n),
        Tree::Sin(_) | Tree::Cos(_) => 1.0,
    }
}

fn build(s: &mut ExprStore, t: &Tree, vars: &[ExprId]) -> ExprId {
    match t {
        Tree::Const(c) => s.num(*c),
        Tree::Var(i) => vars[*i],
        Tree::Add(a, b) => {
            let (a, b) = (build(s, a, vars), build(s, b, vars));
            s.add2(a, b)
        }
        Tree::Sub(a, b) => {
            let (a, b) = (build(s, a, vars), build(s, b, vars));
            s.sub(a, b)
        }
        Tree::Mul(a, b) => {
            let (a, b) = (build(s, a, vars), build(s, b, vars));
            s.mul2(a, b)
        }
        Tree::Pow(a, n) => {
            let a = build(s, a, vars);
            s.pow(a, *n)
        }
        Tree::Sin(a) => {
            let a = build(s, a, vars);
            s.sin(a)
        }
        Tree::Cos(a) => {
            let a = build(s, a, vars);
            s.cos(a)
        }
    }
}

fn setup() -> (ExprStore, Vec<ExprId>, Vec<SymId>) {
    let mut s = ExprStore::new();
    let vars: Vec<ExprId> = ["x", "y", "z"].iter().map(|n| s.symbol(n)).collect();
    let syms = vars
        .iter()
        .map(|&v| s.as_symbol(v).expect("symbol"))
        .collect();
    (s, vars, syms)
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale.max(1.0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn every_form_evaluates_like_the_tree(t in tree(), x in prop::array::uniform3(-1.5f64..1.5)) {
        let (mut s, vars, syms) = setup();
        let e = build(&mut s, &t, &vars);
        let want = eval(&t, &x);
        let sc = scale(&t, &x);
        prop_assume!(want.is_finite() && sc.is_finite() && sc < 1e6);
        prop_assert!(close(s.eval(e, &x), want, sc), "canonical {} vs {want}", s.eval(e, &x));
        let expanded = s.expand(e);
        prop_assert!(close(s.eval(expanded, &x), want, sc), "expanded");
        let nested = s.horner(expanded);
        prop_assert!(close(s.eval(nested, &x), want, sc), "horner");
        let mut program = Program::new(syms.clone());
        let op = program.lower(&s, nested);
        prop_assert!(close(program.eval(op, &x), want, sc), "lowered {} vs {want}", program.eval(op, &x));
    }

    #[test]
    fn derivatives_match_central_differences(t in tree(), x in prop::array::uniform3(-1.5f64..1.5), k in 0usize..3) {
        let (mut s, vars, syms) = setup();
        let e = build(&mut s, &t, &vars);
        let d = s.diff(e, syms[k]);
        let h = 1e-5;
        let (mut xp, mut xm) = (x, x);
        xp[k] += h;
        xm[k] -= h;
        let fd = (eval(&t, &xp) - eval(&t, &xm)) / (2.0 * h);
        let sc = scale(&t, &x);
        prop_assume!(fd.is_finite() && sc < 1e4);
        let got = s.eval(d, &x);
        prop_assert!((got - fd).abs() <= 1e-5 * sc.max(1.0) * 10.0, "∂/∂x{k}: {got} vs {fd}");
    }

    #[test]
    fn equal_trees_are_one_node(t in tree()) {
        let (mut s, vars, _) = setup();
        let a = build(&mut s, &t, &vars);
        let b = build(&mut s, &t, &vars);
        prop_assert_eq!(a, b);
    }
}
