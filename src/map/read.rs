//! What the map readers share: their error, which names the format, the line and the element
//! a file was refused at, and a few checked accessors over `roxmltree` nodes, so that no reader
//! indexes, unwraps or parses a number unchecked.

use super::error::MapError;
use roxmltree::{Document, Node, ParsingOptions};
use thiserror::Error;

/// Largest map file a reader takes, bytes: a country-sized Lanelet2 map is some 100 MB; the
/// DOM of a larger file would take several times its size in memory.
pub const MAX_MAP_BYTES: usize = 512 * 1024 * 1024;
/// Deepest element nesting a reader takes (CommonRoad and Lanelet2 files nest 6 deep).
const MAX_DEPTH: u32 = 64;

/// Why a map file was refused.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ReadError {
    #[error("{format}: the file has {bytes} bytes, more than the {limit} a map may have")]
    TooLarge {
        format: &'static str,
        bytes: usize,
        limit: usize,
    },
    #[error("{format}: line {line}, column {column}: not well-formed XML: {reason}")]
    Xml {
        format: &'static str,
        line: u32,
        column: u32,
        reason: String,
    },
    #[error("{format}: line {line}: <{element}>: {reason}")]
    Element {
        format: &'static str,
        line: u32,
        element: String,
        reason: String,
    },
    #[error("{format}: {source}")]
    Graph {
        format: &'static str,
        #[source]
        source: MapError,
    },
}

/// Parses `text` as XML with the readers' limits (size, nesting; no DTDs, so no entity
/// expansion).
pub fn parse_xml<'a>(format: &'static str, text: &'a str) -> Result<Document<'a>, ReadError> {
    if text.len() > MAX_MAP_BYTES {
        return Err(ReadError::TooLarge {
            format,
            bytes: text.len(),
            limit: MAX_MAP_BYTES,
        });
    }
    let options = ParsingOptions {
        allow_dtd: false,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        ReadError::Xml {
            format,
            line: pos.row,
            column: pos.col,
            reason: e.to_string(),
        }
    })?;
    if let Some(deep) = doc
        .descendants()
        .find(|n| n.is_element() && n.ancestors().count() as u32 > MAX_DEPTH)
    {
        return Err(element_error(
            format,
            deep,
            format!("nested more than {MAX_DEPTH} elements deep"),
        ));
    }
    Ok(doc)
}

/// The line an element starts on (from 1).
pub fn line_of(node: Node) -> u32 {
    node.document().text_pos_at(node.range().start).row
}

/// An error at `node`.
pub fn element_error(format: &'static str, node: Node, reason: impl Into<String>) -> ReadError {
    ReadError::Element {
        format,
        line: line_of(node),
        element: node.tag_name().name().to_string(),
        reason: reason.into(),
    }
}

/// Element children of `node` named `name`.
pub fn children<'a, 'input: 'a>(
    node: Node<'a, 'input>,
    name: &'a str,
) -> impl Iterator<Item = Node<'a, 'input>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == name)
}

/// The first element child named `name`, if any.
pub fn child<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == name)
}

/// The first element child named `name`, or an error naming `node`.
pub fn required_child<'a, 'input>(
    format: &'static str,
    node: Node<'a, 'input>,
    name: &str,
) -> Result<Node<'a, 'input>, ReadError> {
    child(node, name).ok_or_else(|| element_error(format, node, format!("has no <{name}>")))
}

/// The attribute `name` of `node`, or an error naming it.
pub fn required_attr<'a>(
    format: &'static str,
    node: Node<'a, '_>,
    name: &str,
) -> Result<&'a str, ReadError> {
    node.attribute(name)
        .ok_or_else(|| element_error(format, node, format!("has no attribute `{name}`")))
}

/// A finite number from an attribute or text, or an error naming `node` and what was read.
pub fn number(format: &'static str, node: Node, what: &str, text: &str) -> Result<f64, ReadError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(element_error(
            format,
            node,
            format!("{what} is not finite ({v})"),
        )),
        Err(_) => Err(element_error(
            format,
            node,
            format!("{what} is not a number: `{}`", text.trim()),
        )),
    }
}

/// An integer id from an attribute or text.
pub fn integer(format: &'static str, node: Node, what: &str, text: &str) -> Result<i64, ReadError> {
    text.trim().parse::<i64>().map_err(|_| {
        element_error(
            format,
            node,
            format!("{what} is not an integer: `{}`", text.trim()),
        )
    })
}

/// The number in the text of child `name` of `node`.
pub fn child_number(format: &'static str, node: Node, name: &str) -> Result<f64, ReadError> {
    let c = required_child(format, node, name)?;
    number(format, c, name, c.text().unwrap_or(""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn malformed_and_deep_documents_are_refused_with_their_place() {
        match parse_xml("test", "<a>\n<b></a>") {
            Err(ReadError::Xml { line: 2, .. }) => {}
            other => panic!("{other:?}"),
        }
        let deep = "<a>".repeat(70) + &"</a>".repeat(70);
        assert!(matches!(
            parse_xml("test", &deep),
            Err(ReadError::Element { .. })
        ));
        let doc = parse_xml("test", "<r>\n<x v=\"NaN\"/>\n</r>").unwrap();
        let x = child(doc.root_element(), "x").unwrap();
        let e = number("test", x, "v", x.attribute("v").unwrap()).unwrap_err();
        assert_eq!(e.to_string(), "test: line 2: <x>: v is not finite (NaN)");
        assert!(required_child("test", x, "y").is_err());
    }
}
