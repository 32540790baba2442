//! Nothing to build: the build-dependency on `syn` is there for its features only (see the
//! manifest).
fn main() {}
