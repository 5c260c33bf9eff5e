//! The committed C header must be what cbindgen generates from the
//! framework now (each model's committed modelDescription.xml is checked by
//! the conformance suite).

use fmu_packager::{COMMITTED_HEADER, header, root};

#[test]
fn committed_header_is_generated() {
    let committed = std::fs::read_to_string(root().join(COMMITTED_HEADER)).unwrap_or_default();
    assert!(
        committed == header(&root()),
        "{COMMITTED_HEADER} is out of date with framework/src/ffi: run `cargo fmu --write-generated`"
    );
}
