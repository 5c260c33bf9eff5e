//! The committed generated files (C header, modelDescription.xml) must be
//! what the code generates now.

use fmu_packager::{COMMITTED_HEADER, COMMITTED_XML, header, model_description, root};

/// The first differing line of two texts, for a readable failure.
fn first_difference(committed: &str, generated: &str) -> String {
    let (mut a, mut b) = (committed.lines(), generated.lines());
    for line in 1.. {
        match (a.next(), b.next()) {
            (Some(x), Some(y)) if x == y => continue,
            (None, None) => return "only the line endings or the final newline differ".into(),
            (x, y) => {
                return format!(
                    "first difference at line {line}:\n  committed: {}\n  generated: {}",
                    x.unwrap_or("<end of file>"),
                    y.unwrap_or("<end of file>")
                );
            }
        }
    }
    unreachable!()
}

fn assert_committed(path: &str, generated: &str) {
    let file = root().join(path);
    let committed = std::fs::read_to_string(&file).unwrap_or_else(|e| {
        panic!(
            "cannot read {}: {e}; run `cargo fmu --write-generated` to write it",
            file.display()
        )
    });
    assert!(
        committed == generated,
        "{path} is out of date with the code; run `cargo fmu --write-generated` and commit the result\n{}",
        first_difference(&committed, generated)
    );
}

#[test]
fn committed_header_is_generated() {
    assert_committed(COMMITTED_HEADER, &header(&root()));
}

#[test]
fn committed_model_description_is_generated() {
    assert_committed(COMMITTED_XML, &model_description());
}
