// Link libp2geom as pkg-config describes it (std only, no crate), with its
// directory as the run path.
use std::process::Command;

fn pkg_config(args: &[&str]) -> String {
    let out = Command::new("pkg-config")
        .args(args)
        .arg("p2geom")
        .output()
        .expect("pkg-config not found");
    assert!(out.status.success(), "pkg-config p2geom failed: set PKG_CONFIG_PATH");
    String::from_utf8(out.stdout).unwrap().trim().to_string()
}

fn main() {
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
    for flag in pkg_config(&["--libs"]).split_whitespace() {
        if let Some(dir) = flag.strip_prefix("-L") {
            println!("cargo:rustc-link-search=native={}", dir);
        } else if let Some(lib) = flag.strip_prefix("-l") {
            println!("cargo:rustc-link-lib={}", lib);
        }
    }
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", pkg_config(&["--variable=libdir"]));
}
