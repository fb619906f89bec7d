//! Reading a map file by its extension: `.xml` CommonRoad, `.osm` Lanelet2, `.xodr`
//! OpenDRIVE. The library's readers take text; this edge reads the file.

use anyhow::{Context, Result};
use pgame::map::{parse_by_extension, LaneGraph};
use std::path::Path;

/// The lane graph of the map at `path`.
pub fn load(path: &Path) -> Result<LaneGraph> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    parse_by_extension(ext, &text).with_context(|| format!("{}", path.display()))
}
