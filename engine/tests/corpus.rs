//! The malformed-tree corpus: every file in `corpus/bad/` (YAML, and BehaviorTree.CPP XML for
//! the `.xml` files) must fail to load with located
//! errors (file:line:column on every diagnostic), never panic, and give the message stored in
//! its snapshot (`snapshots/corpus__<file>.snap`, each read and checked by hand).

mod common;

use std::path::Path;

use haul_engine::Loader;

#[test]
fn every_bad_tree_gives_located_errors_matching_its_snapshot() {
    let reg = common::registry();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus/bad");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("corpus dir")
        .map(|e| e.expect("entry").path())
        .collect();
    files.sort();
    assert!(
        files.len() >= 30,
        "the corpus holds at least 30 bad trees, found {}",
        files.len()
    );
    for f in files {
        // Load through a relative path so snapshots do not depend on the checkout location.
        let rel = Path::new("tests/corpus/bad").join(f.file_name().expect("name"));
        let prev = std::env::current_dir().expect("cwd");
        std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).expect("cd");
        let res = Loader::new(&reg).load_file(&rel);
        std::env::set_current_dir(prev).expect("cd back");
        let err = match res {
            Ok(_) => panic!("{} loaded but is malformed", rel.display()),
            Err(e) => e,
        };
        assert!(!err.diagnostics.is_empty());
        for d in &err.diagnostics {
            assert!(
                d.loc.line >= 1 && d.loc.col >= 1,
                "{}: unlocated diagnostic {d}",
                rel.display()
            );
            assert!(
                d.loc.file.contains("tests/corpus/"),
                "{}: diagnostic names a file: {d}",
                rel.display()
            );
        }
        let name = f.file_stem().expect("stem").to_string_lossy().to_string();
        insta::assert_snapshot!(name, err.to_string());
    }
}
