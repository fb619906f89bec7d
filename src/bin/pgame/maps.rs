//! Reading a map file by its extension: `.xml` CommonRoad, `.osm` Lanelet2, `.xodr`
//! OpenDRIVE. The library's readers take text; this edge reads the file.

use anyhow::{Context, Result};
use pgame::map::conflict::Controls;
use pgame::map::{parse_by_extension, parse_with_controls, LaneGraph};
use std::path::Path;

/// The lane graph of the map at `path`.
pub fn load(path: &Path) -> Result<LaneGraph> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    parse_by_extension(ext, &text).with_context(|| format!("{}", path.display()))
}

/// The lane graph of the map at `path` and its traffic rules.
pub fn load_with_controls(path: &Path) -> Result<(LaneGraph, Controls)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    parse_with_controls(ext, &text).with_context(|| format!("{}", path.display()))
}
