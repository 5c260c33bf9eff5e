//! The README's variable table is generated from the variable table.

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::docs::readme_with_table;

#[test]
fn readme_variable_table_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let readme = std::fs::read_to_string(path).expect("README.md");
    let expected = readme_with_table::<ExportedModel>(&readme).expect("README has the table markers");
    assert!(
        readme == expected,
        "README.md's variable table is stale: run `cargo fmu --write-generated`"
    );
}
