//! The `ib` command-line program.
fn main() {}
