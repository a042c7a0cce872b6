//! No code: this crate only enables, for every member that depends on it, the dependency
//! features the whole workspace's build with its tests enables (see its `Cargo.toml`), so that
//! every `cargo ... -p MEMBER` command resolves the same features and reuses one build.
