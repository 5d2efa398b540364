//! Property tests of the symbolic engine on random expressions: canonical construction,
//! expansion, Horner nesting and CSE lowering all evaluate to the value of the plain tree;
//! the emitted Rust, compiled by rustc and run, computes bit for bit what the lowered program
//! computes, and so the tree's value; derivatives match central differences; equal trees are
//! one node, whatever order they are built in.

use flexarm_codegen::cse::Program;
use flexarm_codegen::emit::emit_expressions;
use flexarm_codegen::expr::{ExprId, ExprStore, Node, SymId};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::path::Path;
use std::process::Command;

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
    grow(leaf.boxed(), 5, 40)
}

/// Larger trees whose leaves include sin and cos of sums of two coordinates, so that the
/// lowering's addition formulas (sums of angles) come up often.
fn batch_tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        3 => (-3.0f64..3.0).prop_map(Tree::Const),
        3 => (0usize..3).prop_map(Tree::Var),
        1 => (0usize..3, 0usize..3, any::<bool>()).prop_map(|(i, j, sine)| {
            let sum = Box::new(Tree::Add(Box::new(Tree::Var(i)), Box::new(Tree::Var(j))));
            if sine {
                Tree::Sin(sum)
            } else {
                Tree::Cos(sum)
            }
        }),
    ];
    grow(leaf.boxed(), EMITTED_DEPTH, EMITTED_SIZE)
}

/// Random trees over `leaf` of at most `depth` levels and about `size` nodes.
fn grow(leaf: BoxedStrategy<Tree>, depth: u32, size: u32) -> impl Strategy<Value = Tree> {
    leaf.prop_recursive(depth, size, 2, |inner| {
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

/// First-order bound on how much the tree's value moves when every constant, input and
/// intermediate result is perturbed by one unit of relative error: like [`scale`], but sin and
/// cos pass on their argument's perturbation (|sin′|, |cos′| ≤ 1), e.g. sin(c⁹ − y) with
/// c⁹ ≈ −5754 moves by ε·5754, not by ε. Rounding errors are at most (operations)·ε times this.
fn sensitivity(t: &Tree, x: &[f64]) -> f64 {
    let r = |a: &Tree| sensitivity(a, x);
    match t {
        Tree::Const(c) => c.abs(),
        Tree::Var(i) => x[*i].abs(),
        Tree::Add(a, b) | Tree::Sub(a, b) => r(a) + r(b),
        Tree::Mul(a, b) => r(a) * scale(b, x) + scale(a, x) * r(b),
        Tree::Pow(a, n) => f64::from(*n) * scale(a, x).powi(n - 1) * r(a),
        Tree::Sin(a) | Tree::Cos(a) => 1.0 + r(a),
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

/// Agreement of two evaluations of one function that round differently (reordered,
/// expanded or nested forms), given its [`sensitivity`]: each rounding perturbs one value by at
/// most ε = 2.2e-16 relative, so the forms differ by at most (rounding steps)·ε·sensitivity.
/// The trees here expand to at most a few thousand operations, i.e. below ~1e-12 of the
/// sensitivity; 1e-9 leaves three orders of margin, while a wrong coefficient, sign, exponent
/// or parenthesis changes the value by a whole term (at random points, a sizeable part of it).
fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale.max(1.0)
}

/// Step of the central differences: truncation error h²/6·|f‴| and rounding error ε·|f|/h
/// balance near h = (3ε)^(1/3) ≈ 1e-5 for functions of unit scale.
const H: f64 = 1e-5;

/// Central difference of the tree in coordinate `k` with step `h`.
fn central_difference(t: &Tree, x: &[f64; 3], k: usize, h: f64) -> f64 {
    let (mut xp, mut xm) = (*x, *x);
    xp[k] += h;
    xm[k] -= h;
    (eval(t, &xp) - eval(t, &xm)) / (2.0 * h)
}

/// Bound on the magnitudes in ∂t/∂x_k by the chain rule (`scale` for the factors it multiplies).
fn derivative_scale(t: &Tree, x: &[f64], k: usize) -> f64 {
    let d = |a: &Tree| derivative_scale(a, x, k);
    match t {
        Tree::Const(_) => 0.0,
        Tree::Var(i) => f64::from(u8::from(*i == k)),
        Tree::Add(a, b) | Tree::Sub(a, b) => d(a) + d(b),
        Tree::Mul(a, b) => d(a) * scale(b, x) + scale(a, x) * d(b),
        Tree::Pow(a, n) => f64::from(*n) * scale(a, x).powi(n - 1) * d(a),
        Tree::Sin(a) | Tree::Cos(a) => d(a),
    }
}

/// A reference for ∂t/∂x_k at x and how far a correct derivative may be from it.
///
/// The reference is Richardson's extrapolation R = D(h/2) + (D(h/2) − D(h))/3 of central
/// differences D, whose truncation error O(h⁴·f⁽⁵⁾) is far below that of D(h), which is
/// |D(h) − D(h/2)|·4/3 to leading order; so 4·|D(h) − D(h/2)| bounds R's truncation error with
/// margin, without assuming how steep f is (sin of a steep argument has |f‴| ≈ 1e10 in these
/// trees). Rounding adds (steps)·ε·[`sensitivity`]/h to each D: with tens of steps below
/// 1e-9·sensitivity, about 3e-9 in R. The symbolic derivative rounds within (steps)·ε of its
/// own terms, bounded by sensitivity × [`derivative_scale`]. 1e-7 of that product covers both
/// more than thirty times; a wrong derivative (a missing chain-rule factor, a sign) is off by
/// the order of the derivative itself.
fn derivative_reference(t: &Tree, x: &[f64; 3], k: usize) -> (f64, f64) {
    let coarse = central_difference(t, x, k, H);
    let fine = central_difference(t, x, k, H / 2.0);
    let reference = fine + (fine - coarse) / 3.0;
    let magnitude = sensitivity(t, x).max(1.0) * derivative_scale(t, x, k).max(1.0);
    (reference, 4.0 * (coarse - fine).abs() + 1e-7 * magnitude)
}

/// The same expression built differently: operands of `+` and `·` swapped at every node.
fn mirror(t: &Tree) -> Tree {
    let m = |a: &Tree| Box::new(mirror(a));
    match t {
        Tree::Const(_) | Tree::Var(_) => t.clone(),
        Tree::Add(a, b) => Tree::Add(m(b), m(a)),
        Tree::Sub(a, b) => Tree::Sub(m(a), m(b)),
        Tree::Mul(a, b) => Tree::Mul(m(b), m(a)),
        Tree::Pow(a, n) => Tree::Pow(m(a), *n),
        Tree::Sin(a) => Tree::Sin(m(a)),
        Tree::Cos(a) => Tree::Cos(m(a)),
    }
}

/// As [`build`], but the right operand of every binary node is built before the left one, so
/// that the store allocates ids in another order.
fn build_right_first(s: &mut ExprStore, t: &Tree, vars: &[ExprId]) -> ExprId {
    match t {
        Tree::Const(_) | Tree::Var(_) => build(s, t, vars),
        Tree::Add(a, b) | Tree::Sub(a, b) | Tree::Mul(a, b) => {
            let b = build_right_first(s, b, vars);
            let a = build_right_first(s, a, vars);
            match t {
                Tree::Add(..) => s.add2(a, b),
                Tree::Sub(..) => s.sub(a, b),
                _ => s.mul2(a, b),
            }
        }
        Tree::Pow(a, n) => {
            let a = build_right_first(s, a, vars);
            s.pow(a, *n)
        }
        Tree::Sin(a) => {
            let a = build_right_first(s, a, vars);
            s.sin(a)
        }
        Tree::Cos(a) => {
            let a = build_right_first(s, a, vars);
            s.cos(a)
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn every_form_evaluates_like_the_tree(t in tree(), x in prop::array::uniform3(-1.5f64..1.5)) {
        let (mut s, vars, syms) = setup();
        let e = build(&mut s, &t, &vars);
        let want = eval(&t, &x);
        let sc = sensitivity(&t, &x);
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
        let (fd, tol) = derivative_reference(&t, &x, k);
        prop_assume!(fd.is_finite() && tol.is_finite() && sensitivity(&t, &x) < 1e4);
        let got = s.eval(d, &x);
        prop_assert!((got - fd).abs() <= tol, "∂/∂x{k}: {got} vs {fd} ± {tol:e}");
        // The nested form of the derivative, as the generator emits ∂M/∂ζ, and its lowering.
        let expanded = s.expand(d);
        let nested = s.horner(expanded);
        let got = s.eval(nested, &x);
        prop_assert!((got - fd).abs() <= tol, "nested ∂/∂x{k}: {got} vs {fd} ± {tol:e}");
        let mut program = Program::new(syms.clone());
        let op = program.lower(&s, nested);
        let got = program.eval(op, &x);
        prop_assert!((got - fd).abs() <= tol, "lowered ∂/∂x{k}: {got} vs {fd} ± {tol:e}");
    }

    #[test]
    fn equal_trees_are_one_node(t in tree(), noise in tree()) {
        // Hash-consing: a structurally equal expression is the same node however it is built.
        // The store first holds an unrelated expression, then the mirrored tree built right
        // operand first; the tree itself, built left operand first, must then be that node and
        // create no node at all.
        let (mut s, vars, _) = setup();
        build(&mut s, &noise, &vars);
        let mirrored = build_right_first(&mut s, &mirror(&t), &vars);
        let nodes = s.len();
        let a = build(&mut s, &t, &vars);
        prop_assert_eq!(a, mirrored);
        prop_assert_eq!(s.len(), nodes, "building an equal expression created nodes");
    }
}

/// Seed of the emitted-code test: the batch of expressions is fixed, so the test is
/// deterministic (a failure names the entry; change the seed to explore other batches).
const EMITTED_SEED: [u8; 32] = *b"flexarm emitted-code test seed 1";
/// Expressions compiled in one batch (one rustc run per test run).
const EMITTED_TREES: usize = 400;
/// Depth and size of the batch's trees (larger than the other properties' trees: one batch
/// replaces hundreds of cases).
const EMITTED_DEPTH: u32 = 8;
const EMITTED_SIZE: u32 = 160;
/// Smaller trees are the proptest cases' domain; the batch takes larger ones.
const EMITTED_MIN_NODES: usize = 8;
/// Points each compiled function is evaluated at.
const EMITTED_POINTS: usize = 6;
/// Trees whose expansion has more terms than this are left out, so that rustc compiles the
/// batch in about a second.
const EMITTED_MAX_TERMS: usize = 300;

/// What each case contributes to the batch, in order.
const FORMS: [&str; 4] = [
    "canonical",
    "nested",
    "nested derivative",
    "w minus the nested form",
];

/// Number of nodes of a tree.
fn nodes(t: &Tree) -> usize {
    match t {
        Tree::Const(_) | Tree::Var(_) => 1,
        Tree::Add(a, b) | Tree::Sub(a, b) | Tree::Mul(a, b) => 1 + nodes(a) + nodes(b),
        Tree::Pow(a, _) | Tree::Sin(a) | Tree::Cos(a) => 1 + nodes(a),
    }
}

/// Number of terms of a canonical sum (1 for anything else).
fn terms(s: &ExprStore, e: ExprId) -> usize {
    match s.node(e) {
        Node::Add(_, ts) => ts.len(),
        _ => 1,
    }
}

/// (c) The emitted Rust itself. A fixed batch of random trees is built on one store (so that
/// entries share subexpressions, as a generated matrix's do), each as its canonical form, its
/// nested (expanded, Horner) form and the nested form of one partial derivative; all of them
/// go through the generator's lowering and printer (`emit_expressions`) into one function,
/// which rustc compiles into a small program run at fixed random points.
///
/// Its outputs must equal, bit for bit, the lowered program's own evaluation (`Program::eval`):
/// the printed code performs the same IEEE operations in the same order (Rust neither
/// reassociates nor contracts floating point), so any difference is a printing error
/// (precedence, a parenthesis, a sign, a constant that does not round-trip, a temporary bound
/// to the wrong value). They must also agree with the plain tree within [`close`], and the
/// derivatives with central differences of the tree as [`derivative_reference`] says.
#[test]
fn emitted_rust_evaluates_like_the_tree() {
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &EMITTED_SEED),
    );
    // (x, y, z, w)
    let points: Vec<[f64; 4]> = (0..EMITTED_POINTS)
        .map(|_| {
            prop::array::uniform4(-1.5f64..1.5)
                .new_tree(&mut runner)
                .expect("point")
                .current()
        })
        .collect();
    let (mut s, vars, syms) = setup();
    let w = s.symbol("w");
    // (tree, coordinate k of the derivative, [canonical, nested, nested ∂/∂x_k])
    let mut cases: Vec<(Tree, usize, [ExprId; 3])> = Vec::new();
    let mut attempts = 0;
    let strategy = batch_tree();
    while cases.len() < EMITTED_TREES {
        attempts += 1;
        assert!(attempts < 20 * EMITTED_TREES, "too few usable random trees");
        let t = strategy.new_tree(&mut runner).expect("tree").current();
        let usable = points.iter().all(|x| {
            let sc = sensitivity(&t, x);
            eval(&t, x).is_finite() && sc.is_finite() && sc < 1e4
        });
        if !usable || nodes(&t) < EMITTED_MIN_NODES {
            continue;
        }
        let e = build(&mut s, &t, &vars);
        let expanded = s.expand(e);
        if terms(&s, expanded) > EMITTED_MAX_TERMS {
            continue;
        }
        let nested = s.horner(expanded);
        let k = cases.len() % 3;
        let d = s.diff(e, syms[k]);
        let d = s.expand(d);
        let d = s.horner(d);
        cases.push((t, k, [e, nested, d]));
    }
    // A fourth form per case, w − nested with w a symbol the trees do not use: lowered after
    // the nested sum, it starts from that sum with the sign flipped (`w − t12`, t12 the shared
    // sum), the lowering's negated partial-sum reuse that Christoffel symbols rely on and that
    // unrelated random trees almost never reach.
    let differences: Vec<ExprId> = cases.iter().map(|c| s.sub(w, c.2[1])).collect();
    let exprs: Vec<ExprId> = cases
        .iter()
        .zip(&differences)
        .flat_map(|(c, &d)| [c.2[0], c.2[1], c.2[2], d])
        .collect();
    // x and y are angles (their sin/cos are inputs; sin/cos of their sums use the addition
    // formulas); sin and cos of anything else, z included, are computed.
    let emitted = emit_expressions(&s, &syms[..2], &exprs);
    let values = run_emitted(&emitted.source, &points, exprs.len());
    let mut failures = Vec::new();
    for (x, out) in points.iter().zip(&values) {
        for (c, (t, k, _)) in cases.iter().enumerate() {
            let want = eval(t, x);
            let sc = sensitivity(t, x);
            let (fd, tol) = derivative_reference(t, &[x[0], x[1], x[2]], *k);
            for (form, name) in FORMS.iter().enumerate() {
                let i = FORMS.len() * c + form;
                let e = exprs[i];
                let got = out[i];
                let program = emitted.program.eval(emitted.outputs[i], x);
                let agrees = match form {
                    2 => !(fd.is_finite() && tol.is_finite()) || (got - fd).abs() <= tol,
                    3 => close(got, x[3] - want, x[3].abs() + sc),
                    _ => close(got, want, sc),
                };
                if got.to_bits() != program.to_bits() || !agrees {
                    failures.push(format!(
                        "case {c} ({name}) at {x:?}: compiled {got:e}, program {program:e}, \
                         tree {want:e}, ∂/∂x{k} by differences {fd:e} ± {tol:e}, sensitivity \
                         {sc:e}\n  tree {t:?}\n  expression {}",
                        s.display(e)
                    ));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} emitted values wrong:\n{}",
        failures.len(),
        points.len() * exprs.len(),
        failures[..failures.len().min(10)].join("\n")
    );
}

/// The `main` of the compiled test program: reads points (one value per line as hex bits)
/// and prints every output of every point as hex bits.
const MAIN_RS: &str = r#"mod emitted;

fn main() {
    let path = std::env::args().nth(1).expect("input file");
    let text = std::fs::read_to_string(path).expect("read inputs");
    let values: Vec<f64> = text
        .lines()
        .map(|l| f64::from_bits(u64::from_str_radix(l, 16).expect("hex")))
        .collect();
    let mut out = [0.0; emitted::OUTPUTS];
    let mut text = String::new();
    for point in values.chunks(emitted::DOF) {
        let zeta: [f64; emitted::DOF] = point.try_into().expect("one point");
        // The same libm sin/cos as Program::eval uses for the angle inputs.
        let trig = emitted::Trig {
            sin: emitted::ANGLE_INDICES.map(|i| zeta[i].sin()),
            cos: emitted::ANGLE_INDICES.map(|i| zeta[i].cos()),
        };
        emitted::f(&zeta, &trig, &mut out);
        for v in out {
            text.push_str(&format!("{:016x}\n", v.to_bits()));
        }
    }
    print!("{text}");
}
"#;

/// Compiles the emitted module with [`MAIN_RS`] (rustc from `$RUSTC`, else `rustc`), runs it
/// at `points` and returns the outputs per point.
fn run_emitted(module: &str, points: &[[f64; 4]], outputs: usize) -> Vec<Vec<f64>> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "emitted-code-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos())
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("emitted.rs"), module).expect("write emitted.rs");
    std::fs::write(dir.join("main.rs"), MAIN_RS).expect("write main.rs");
    let inputs: String = points
        .iter()
        .flatten()
        .map(|v| format!("{:016x}\n", v.to_bits()))
        .collect();
    std::fs::write(dir.join("inputs.txt"), inputs).expect("write inputs");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let exe = dir.join("emitted");
    let compiled = Command::new(&rustc)
        .args([
            "--edition",
            "2021",
            "-C",
            "opt-level=0",
            "-C",
            "debuginfo=0",
        ])
        .arg("-o")
        .arg(&exe)
        .arg(dir.join("main.rs"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {rustc}: {e}"));
    assert!(
        compiled.status.success(),
        "the emitted code does not compile (kept in {}):\n{}",
        dir.display(),
        String::from_utf8_lossy(&compiled.stderr)
    );
    let run = Command::new(&exe)
        .arg(dir.join("inputs.txt"))
        .output()
        .expect("run the compiled program");
    assert!(
        run.status.success(),
        "the compiled program failed (kept in {}): {}",
        dir.display(),
        String::from_utf8_lossy(&run.stderr)
    );
    let values: Vec<f64> = String::from_utf8(run.stdout)
        .expect("utf-8")
        .lines()
        .map(|l| f64::from_bits(u64::from_str_radix(l, 16).expect("hex")))
        .collect();
    assert_eq!(
        values.len(),
        points.len() * outputs,
        "one value per output and point"
    );
    let _ = std::fs::remove_dir_all(&dir);
    values.chunks(outputs).map(<[f64]>::to_vec).collect()
}
