//! A map file's format from its name: `.xml` CommonRoad, `.osm` Lanelet2, `.xodr` OpenDRIVE,
//! for the edges (CLI, nodes) that read a file a user names and want its lane graph.

use super::conflict::Controls;
use super::{commonroad, lanelet2, opendrive, LaneGraph, ReadError};
use thiserror::Error;

/// Why a named map gives no lane graph.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum MapFileError {
    #[error(
        "unknown map format `{0}` (expected .xml CommonRoad, .osm Lanelet2 or .xodr OpenDRIVE)"
    )]
    UnknownFormat(String),
    #[error(transparent)]
    Read(#[from] ReadError),
}

/// The lane graph of `text`, read as the format `extension` (without the dot, any case)
/// names, with each reader's default options.
pub fn parse_by_extension(extension: &str, text: &str) -> Result<LaneGraph, MapFileError> {
    Ok(match extension.to_ascii_lowercase().as_str() {
        "xml" => commonroad::parse(text)?.graph,
        "osm" => lanelet2::parse(text, &lanelet2::Lanelet2Options::default())?.graph,
        "xodr" => opendrive::parse(text, &opendrive::OpenDriveOptions::default())?.graph,
        other => return Err(MapFileError::UnknownFormat(other.to_string())),
    })
}

/// [`parse_by_extension`] with the map's traffic rules for its conflict areas
/// ([`Controls::from_commonroad`], [`Controls::from_lanelet2`], [`Controls::from_opendrive`]).
pub fn parse_with_controls(
    extension: &str,
    text: &str,
) -> Result<(LaneGraph, Controls), MapFileError> {
    Ok(match extension.to_ascii_lowercase().as_str() {
        "xml" => {
            let sc = commonroad::parse(text)?;
            let controls = Controls::from_commonroad(&sc);
            (sc.graph, controls)
        }
        "osm" => {
            let map = lanelet2::parse(text, &lanelet2::Lanelet2Options::default())?;
            let controls = Controls::from_lanelet2(&map);
            (map.graph, controls)
        }
        "xodr" => {
            let map = opendrive::parse(text, &opendrive::OpenDriveOptions::default())?;
            let controls = Controls::from_opendrive(&map);
            (map.graph, controls)
        }
        other => return Err(MapFileError::UnknownFormat(other.to_string())),
    })
}
