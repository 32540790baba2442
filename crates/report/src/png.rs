//! PNG copies of the SVG figures: the SVG is rasterised by `resvg` with a font built into
//! the binary (DejaVu Sans, `fonts/DejaVuSans.ttf`, Bitstream Vera licence in
//! `fonts/DejaVuSans-LICENSE.txt`), so the pixels do not depend on the fonts a machine has
//! and the same SVG always gives the same PNG bytes.

use std::sync::{Arc, OnceLock};

use mrdamp_core::Error;
use resvg::{tiny_skia, usvg};

static FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

fn options() -> &'static usvg::Options<'static> {
    static OPTIONS: OnceLock<usvg::Options<'static>> = OnceLock::new();
    OPTIONS.get_or_init(|| {
        let mut fonts = usvg::fontdb::Database::new();
        fonts.load_font_data(FONT.to_vec());
        fonts.set_sans_serif_family("DejaVu Sans");
        usvg::Options {
            fontdb: Arc::new(fonts),
            font_family: "DejaVu Sans".into(),
            ..usvg::Options::default()
        }
    })
}

/// The PNG bytes of `svg` at its own size (one pixel per SVG unit), on a white background.
///
/// # Errors
/// [`Error::Data`] when the SVG cannot be parsed or has no area.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, Error> {
    let bad = |why: String| Error::data("figure", why);
    let tree = usvg::Tree::from_str(svg, options()).map_err(|e| bad(format!("SVG: {e}")))?;
    let size = tree.size().to_int_size();
    let mut pixels = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| bad("the figure has no area".into()))?;
    pixels.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixels.as_mut());
    pixels.encode_png().map_err(|e| bad(format!("PNG encoding: {e}")))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_rasterises_deterministically_with_its_text() {
        let svg = r#"<svg width="120" height="40" xmlns="http://www.w3.org/2000/svg">
            <text x="4" y="28" font-family="sans-serif" font-size="20">mrdamp</text></svg>"#;
        let png = svg_to_png(svg).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        assert_eq!(png, svg_to_png(svg).unwrap());
        // The text was drawn: the picture is not blank white.
        let blank =
            svg_to_png(r#"<svg width="120" height="40" xmlns="http://www.w3.org/2000/svg"/>"#).unwrap();
        assert_ne!(png, blank);
        assert!(svg_to_png("<svg").is_err());
    }
}
