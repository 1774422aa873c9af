//! Records the git commit the binary is built from (spec §14), for
//! `fuzzynav --version` and the `fuzzynav.commit` of every JSON output.
//!
//! Outside a git checkout of this workspace (a source tarball, a crate
//! download, sources copied into another repository) or without git,
//! nothing is recorded and the commit reads as null: the build must not fail
//! for want of a repository.

use std::path::{Path, PathBuf};
use std::process::Command;

fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(args)
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

fn main() {
    let dir = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    println!("cargo:rerun-if-changed=build.rs");
    // The checkout must be this workspace's own: sources copied into some
    // other repository would otherwise report that repository's commit.
    let workspace = dir.join("../..").canonicalize().ok();
    let toplevel = git(&dir, &["rev-parse", "--show-toplevel"])
        .and_then(|t| PathBuf::from(t).canonicalize().ok());
    let own = workspace.is_some() && workspace == toplevel;
    let commit = git(&dir, &["rev-parse", "--verify", "HEAD"])
        .filter(|c| own && c.len() == 40 && c.bytes().all(|b| b.is_ascii_hexdigit()));
    if let Some(c) = &commit {
        println!("cargo:rustc-env=FUZZYNAV_COMMIT={c}");
        // Build again when HEAD moves: HEAD itself (a checkout), the branch
        // it points to (a commit) and the packed refs (a gc). Only files that
        // exist are named, or cargo would rerun this on every build.
        let mut watch = vec!["HEAD".to_string(), "packed-refs".to_string()];
        if let Some(branch) = git(&dir, &["symbolic-ref", "-q", "HEAD"]) {
            watch.push(branch);
        }
        for name in watch {
            if let Some(p) = git(&dir, &["rev-parse", "--git-path", &name]) {
                let p = dir.join(p);
                if p.exists() {
                    println!("cargo:rerun-if-changed={}", p.display());
                }
            }
        }
    }
}
