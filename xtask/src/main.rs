//! xtask: validations and benchmarks.
fn main() {}
