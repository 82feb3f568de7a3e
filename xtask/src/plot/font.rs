//! A TrueType font for text in plots, found on this machine at run time.
//!
//! Nothing is embedded: the first readable file among `$IB_PLOT_FONT` and the usual places of
//! DejaVu Sans, Liberation Sans, FreeSans or Arial (Debian/Ubuntu, Fedora, Arch, macOS,
//! Windows) is registered with plotters as [`FAMILY`]. Debian's `fonts-dejavu-core` provides
//! the first candidate. Without any, plots are drawn without text.

use plotters::style::{FontStyle, register_font};
use std::sync::OnceLock;

/// The plotters font family name under which the font is registered.
pub const FAMILY: &str = "ib-plot-sans";

/// Where to look, in order (after `$IB_PLOT_FONT`).
const CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/liberation-sans/LiberationSans-Regular.ttf",
    "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
    "C:\\Windows\\Fonts\\arial.ttf",
];

/// The path of the registered font, or `None` if none was found; looks only once.
pub fn found() -> Option<&'static str> {
    static FOUND: OnceLock<Option<String>> = OnceLock::new();
    FOUND
        .get_or_init(|| {
            let env = std::env::var("IB_PLOT_FONT").ok();
            env.iter()
                .map(String::as_str)
                .chain(CANDIDATES.iter().copied())
                .find(|path| {
                    let Ok(bytes) = std::fs::read(path) else {
                        return false;
                    };
                    // Registered once per process: leaking the bytes gives the `'static`
                    // lifetime plotters wants.
                    register_font(FAMILY, FontStyle::Normal, Vec::leak(bytes)).is_ok()
                })
                .map(str::to_owned)
        })
        .as_deref()
}
