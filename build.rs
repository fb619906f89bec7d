//! Records the commit the binary is built from (`PGAME_COMMIT`), which a study's
//! `manifest.json` states and `pgame study merge` compares across shards.
//!
//! A build outside a git checkout (a container image built from a source copy) passes it in
//! the environment: `PGAME_COMMIT=$(git rev-parse HEAD) cargo build ...`; without either it is
//! `unknown`. Uncommitted changes are not recorded.

use std::path::Path;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    (out.status.success() && !text.trim().is_empty()).then(|| text.trim().to_string())
}

fn main() {
    println!("cargo:rerun-if-env-changed=PGAME_COMMIT");
    let commit = match std::env::var("PGAME_COMMIT") {
        Ok(c) if !c.trim().is_empty() => c.trim().to_string(),
        _ => {
            // Re-run when HEAD moves: the HEAD file, the branch it names and packed refs.
            for file in ["HEAD", "packed-refs"] {
                if let Some(p) = git(&["rev-parse", "--git-path", file]) {
                    rerun_if_changed(&p);
                }
            }
            if let Some(branch) = git(&["symbolic-ref", "-q", "HEAD"]) {
                if let Some(p) = git(&["rev-parse", "--git-path", &branch]) {
                    rerun_if_changed(&p);
                }
            }
            git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into())
        }
    };
    println!("cargo:rustc-env=PGAME_COMMIT={commit}");
}

/// Watches a file `git rev-parse --git-path` named (relative to the manifest directory). A
/// file that does not exist is not watched: cargo would re-run the script on every build.
fn rerun_if_changed(p: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(p);
    if path.exists() {
        println!("cargo:rerun-if-changed={}", path.display());
    }
}
