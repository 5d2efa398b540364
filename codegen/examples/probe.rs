fn main() {
    let path = std::path::Path::new(&std::env::args().nth(1).unwrap()).to_path_buf();
    let m = flexarm_codegen::Model::from_file(&path).unwrap();
    let t = std::time::Instant::now();
    let (d, k) = flexarm_codegen::generate(&m, "x");
    eprintln!("time {:?} nodes {}", t.elapsed(), d.store.len());
    for (n, c) in &k.counts {
        eprintln!("{n}: {c:?} total {}", c.total());
    }
    dump(&d);
    std::fs::write("/tmp/probe_lib.rs", &k.lib_rs).unwrap();
    std::fs::write(
        "/tmp/probe_listing.txt",
        flexarm_codegen::listing::listing(&d),
    )
    .unwrap();
}
#[allow(dead_code)]
fn dump(d: &flexarm_codegen::Dynamics) {
    for (i, row) in d.nested.cm.iter().enumerate() {
        for (j, &e) in row.iter().enumerate() {
            if j >= i && d.store.as_num(e) != Some(0.0) {
                eprintln!("Cm[{i},{j}] = {}", d.store.display(e));
            }
        }
    }
}
