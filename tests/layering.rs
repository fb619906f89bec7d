//! The library's rooms import downwards only, and no two modules import each other around a
//! circle. The order of the rooms is the `layers` block of docs/architecture.md (bottom
//! first): a module may name only its own room and the rooms listed before it. Every
//! `crate::`, `super::` and (in the binaries) `pgame::` path in a source file counts, code and
//! doc comments alike, so a doc link upwards fails too.
//!
//! A circle is a set of modules that reach each other through their imports, other than a
//! module and the modules inside it (a parent declares its children and re-exports them; a
//! child uses its parent's items).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The rooms, bottom first, from the `layers` block of docs/architecture.md.
fn layers() -> Vec<String> {
    let doc = std::fs::read_to_string(Path::new(ROOT).join("docs/architecture.md"))
        .expect("docs/architecture.md");
    let start = doc.find("```layers\n").expect("a ```layers block") + "```layers\n".len();
    let end = start + doc[start..].find("```").expect("the block's end");
    doc[start..end]
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect()
}

/// Every .rs file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read_dir") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// A module path such as `["planner", "envelope", "highway"]`; the binaries' modules start
/// with `bin` and the binary's name.
type ModPath = Vec<String>;

/// The module a source file defines (relative to src/).
fn module_of(rel: &Path) -> ModPath {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let file = parts.pop().expect("file name");
    let stem = file.trim_end_matches(".rs");
    if !matches!(stem, "mod" | "lib" | "main") {
        parts.push(stem.to_string());
    }
    parts
}

/// The paths named in `text` after `crate::`, `super::`, `self::` and `pgame::`, each as its
/// anchor and its segments (a `{...}` group expands into one path per member).
fn named_paths(text: &str) -> Vec<(String, Vec<String>)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let rest = &bytes[i..];
        let anchor = ["crate::", "super::", "self::", "pgame::"]
            .into_iter()
            .find(|a| rest.starts_with(a.as_bytes()));
        let boundary = i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        match anchor {
            Some(a) if boundary => {
                let mut paths = Vec::new();
                let end = parse_tree(text, i + a.len(), Vec::new(), &mut paths);
                for p in paths {
                    out.push((a.trim_end_matches("::").to_string(), p));
                }
                i = end.max(i + 1);
            }
            _ => i += 1,
        }
    }
    out
}

/// Parses a use tree at `i` (segments joined by `::`, `{a, b::c}` groups), pushing every
/// path with `prefix`; returns where it ended.
fn parse_tree(text: &str, mut i: usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) -> usize {
    let bytes = text.as_bytes();
    let mut path = prefix;
    loop {
        if i < bytes.len() && bytes[i] == b'{' {
            i += 1;
            loop {
                while i < bytes.len() && (bytes[i].is_ascii_whitespace() || bytes[i] == b',') {
                    i += 1;
                }
                if i >= bytes.len() || bytes[i] == b'}' {
                    return i + 1;
                }
                let before = i;
                i = parse_tree(text, i, path.clone(), out);
                if i == before {
                    i += 1;
                }
            }
        }
        let start = i;
        while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
            i += 1;
        }
        if i == start {
            out.push(path);
            return i;
        }
        path.push(text[start..i].to_string());
        if text[i..].starts_with("::") {
            i += 2;
        } else {
            out.push(path);
            return i;
        }
    }
}

/// The longest module of `modules` that `path` (absolute, segments) lies in.
fn resolve(path: &[String], modules: &BTreeSet<ModPath>) -> Option<ModPath> {
    (1..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|m| modules.contains(m))
}

struct Crate {
    /// Module of each file, and the modules named by each file (resolved).
    imports: BTreeMap<ModPath, BTreeSet<ModPath>>,
}

fn scan(src: &Path) -> Crate {
    let mut files = Vec::new();
    sources(src, &mut files);
    let mods: Vec<(ModPath, String)> = files
        .iter()
        .map(|f| {
            let rel = f.strip_prefix(src).expect("under src");
            let mut m = module_of(rel);
            // A binary's single-file main is its crate root: `bin/pgame_planner.rs`.
            if m.len() == 2 && m[0] == "bin" && !rel.starts_with("bin/pgame/") {
                m = vec!["bin".into(), m[1].clone()];
            }
            (m, std::fs::read_to_string(f).expect("read"))
        })
        .collect();
    let modules: BTreeSet<ModPath> = mods.iter().map(|(m, _)| m.clone()).collect();
    let mut imports: BTreeMap<ModPath, BTreeSet<ModPath>> = BTreeMap::new();
    for (m, text) in &mods {
        let in_bin = m.first().is_some_and(|r| r == "bin");
        // `crate` of a binary module is its binary's root (`bin/<name>`).
        let crate_root: ModPath = if in_bin { m[..2].to_vec() } else { Vec::new() };
        // The module `super::` and `self::` start from: a file's own module is `self`.
        let own = m.clone();
        let parent: ModPath = if m.is_empty() {
            Vec::new()
        } else {
            m[..m.len() - 1].to_vec()
        };
        let set = imports.entry(m.clone()).or_default();
        for (anchor, segs) in named_paths(text) {
            let mut abs = match anchor.as_str() {
                "crate" => crate_root.clone(),
                "pgame" if in_bin => Vec::new(),
                "pgame" => continue,
                "self" => own.clone(),
                _ => parent.clone(),
            };
            let mut segs = segs.as_slice();
            while segs.first().is_some_and(|s| s == "super") {
                abs.pop();
                segs = &segs[1..];
            }
            abs.extend(segs.iter().cloned());
            if let Some(target) = resolve(&abs, &modules) {
                if &target != m {
                    set.insert(target);
                }
            }
        }
    }
    Crate { imports }
}

/// The room of a module: its first segment (`bin` for the binaries).
fn room(m: &ModPath) -> Option<&str> {
    m.first().map(String::as_str)
}

/// `from -> to` for every import of a room listed after the importing one.
fn upward_imports(krate: &Crate, layers: &[String]) -> Vec<String> {
    let rank = |r: &str| {
        layers
            .iter()
            .position(|l| l == r)
            .unwrap_or_else(|| panic!("room `{r}` is not in docs/architecture.md's layers"))
    };
    let mut upward = Vec::new();
    for (from, targets) in &krate.imports {
        let Some(from_room) = room(from) else {
            continue;
        };
        for to in targets {
            let Some(to_room) = room(to) else { continue };
            if rank(to_room) > rank(from_room) {
                upward.push(format!("{} -> {}", from.join("::"), to.join("::")));
            }
        }
    }
    upward
}

/// Whether one module lies inside the other (or is it).
fn nested(a: &ModPath, b: &ModPath) -> bool {
    a.starts_with(b) || b.starts_with(a)
}

/// Circles kept on purpose, each with its reason.
const KEPT_CIRCLES: &[(&[&str], &str)] = &[(
    &["sim::behaviour", "sim::traffic", "sim::world"],
    "the simulated world steps its vehicles' behaviours, and a behaviour (the NE planners, \
     IDM/MOBIL traffic) decides from the world it is in: one closed loop split over three files",
)];

/// The circles: sets of modules that reach each other through imports between modules
/// neither of which contains the other.
fn circles(krate: &Crate) -> BTreeSet<Vec<String>> {
    let edges: BTreeMap<&ModPath, Vec<&ModPath>> = krate
        .imports
        .iter()
        .map(|(from, to)| (from, to.iter().filter(|t| !nested(from, t)).collect()))
        .collect();
    let reach = |start: &ModPath| -> BTreeSet<ModPath> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![start.clone()];
        while let Some(m) = stack.pop() {
            for next in edges.get(&m).into_iter().flatten() {
                if seen.insert((*next).clone()) {
                    stack.push((*next).clone());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&ModPath, BTreeSet<ModPath>> =
        edges.keys().map(|m| (*m, reach(m))).collect();
    let mut out = BTreeSet::new();
    for (m, r) in &reaches {
        if r.contains(*m) {
            out.insert(
                reaches
                    .iter()
                    .filter(|(o, ro)| ro.contains(*m) && r.contains(**o))
                    .map(|(o, _)| o.join("::"))
                    .collect(),
            );
        }
    }
    out
}

#[test]
fn rooms_import_downwards_only() {
    let upward = upward_imports(&scan(&Path::new(ROOT).join("src")), &layers());
    assert!(
        upward.is_empty(),
        "imports pointing up the layers of docs/architecture.md:\n  {}",
        upward.join("\n  ")
    );
}

#[test]
fn no_circles_between_modules() {
    let mut circles = circles(&scan(&Path::new(ROOT).join("src")));
    for (kept, _why) in KEPT_CIRCLES {
        circles.remove(&kept.iter().map(|m| m.to_string()).collect::<Vec<_>>());
    }
    assert!(
        circles.is_empty(),
        "modules importing each other around a circle:\n  {}",
        circles
            .iter()
            .map(|c| c.join(" <-> "))
            .collect::<Vec<_>>()
            .join("\n  ")
    );
}

/// The checks fail on a tree with a planted upward import (a doc link, in a grouped `use`)
/// and a planted circle between two sibling modules.
#[test]
fn the_checks_catch_a_planted_upward_import_and_circle() {
    let dir = std::env::temp_dir().join(format!("pgame-layering-{}", std::process::id()));
    let write = |rel: &str, text: &str| {
        let p = dir.join(rel);
        std::fs::create_dir_all(p.parent().expect("parent")).expect("mkdir");
        std::fs::write(p, text).expect("write");
    };
    write("lib.rs", "pub mod planner;\npub mod sim;\n");
    write("planner/mod.rs", "pub mod a;\npub mod b;\n");
    write("planner/a.rs", "use super::b::Thing;\n");
    write(
        "planner/b.rs",
        "use crate::{game::Game, planner::a::Other};\n",
    );
    write("sim/mod.rs", "pub mod world;\n");
    write("sim/world.rs", "use crate::planner::a::Other;\n");
    let clean = scan(&dir);
    let layers: Vec<String> = ["planner", "sim"].map(String::from).to_vec();
    assert!(upward_imports(&clean, &layers).is_empty());
    let found = circles(&clean);
    assert_eq!(
        found.into_iter().collect::<Vec<_>>(),
        vec![vec!["planner::a".to_string(), "planner::b".to_string()]]
    );
    write(
        "planner/a.rs",
        "/// Links [`crate::sim::world::World`].\npub struct Other;\n",
    );
    let planted = scan(&dir);
    assert_eq!(
        upward_imports(&planted, &layers),
        vec!["planner::a -> sim::world".to_string()]
    );
    std::fs::remove_dir_all(&dir).ok();
}
