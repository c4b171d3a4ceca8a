//! Enables the AVX-512 kernel of the batched equations of motion
//! (`cfg(haulride_avx512)`) when the compiler has the AVX-512 intrinsics,
//! stable since Rust 1.89; older compilers (down to the crate's
//! `rust-version`) build the portable and AVX2 kernels only.

use std::process::Command;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(haulride_avx512)");
    println!("cargo::rerun-if-changed=build.rs");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let minor = Command::new(rustc)
        .arg("--version")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .and_then(|v| {
            // "rustc 1.89.0 (29483883e 2025-08-04)"
            let version = v.split_whitespace().nth(1)?;
            let mut parts = version.split('.');
            let major: u32 = parts.next()?.parse().ok()?;
            let minor: u32 = parts.next()?.parse().ok()?;
            (major == 1).then_some(minor)
        });
    if minor.is_some_and(|m| m >= 89) {
        println!("cargo::rustc-cfg=haulride_avx512");
    }
}
