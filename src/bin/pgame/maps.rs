//! Reading a map file by its extension: `.xml` CommonRoad, `.osm` Lanelet2, `.xodr`
//! OpenDRIVE. The library's readers take text; this edge reads the file.

use anyhow::{bail, Context, Result};
use pgame::map::{commonroad, lanelet2, opendrive, LaneGraph};
use std::path::Path;

/// The lane graph of the map at `path`.
pub fn load(path: &Path) -> Result<LaneGraph> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let graph = match ext.as_deref() {
        Some("xml") => commonroad::parse(&text).map(|s| s.graph),
        Some("osm") => {
            lanelet2::parse(&text, &lanelet2::Lanelet2Options::default()).map(|m| m.graph)
        }
        Some("xodr") => {
            opendrive::parse(&text, &opendrive::OpenDriveOptions::default()).map(|m| m.graph)
        }
        _ => bail!(
            "{}: unknown map format (expected .xml CommonRoad, .osm Lanelet2 or .xodr OpenDRIVE)",
            path.display()
        ),
    };
    graph.with_context(|| format!("{}", path.display()))
}
