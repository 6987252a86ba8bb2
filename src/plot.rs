//! τᵢ(t) along a trajectory, drawn for a handout: one panel per joint with τ and its parts
//! M q̈, V and G (the notes' terms), axes with units and a legend, as SVG or PNG (plotters).

use crate::batch::Sample;
use crate::dynamics::JointKind;
use crate::i18n::{Lang, ReportMsg};
use plotters::prelude::*;
use std::path::Path;

/// The font the figures are drawn with (DejaVu Sans, assets/DejaVuSans-LICENSE): PNGs need glyphs.
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The curves of each panel: name, colour, and the value at a sample for joint k.
type Curve = (&'static str, RGBColor, fn(&Sample, usize) -> f64);

/// τ, then the parts, in the order of τ = M q̈ + V + G.
pub const CURVES: [Curve; 4] = [
    ("τ", RGBColor(0, 0, 0), |s, k| s.tau[k]),
    ("M q̈", RGBColor(31, 119, 180), |s, k| s.parts.m_qdd[k]),
    ("V", RGBColor(255, 127, 14), |s, k| s.parts.v[k]),
    ("G", RGBColor(44, 160, 44), |s, k| s.parts.g[k]),
];

/// `τ₂ (N·m)` for a revolute joint, `F₃ (N)` for a prismatic one (the notes' 𝓕ᵢ).
pub fn axis_label(kind: JointKind, joint: usize) -> String {
    let sub = crate::scripts::lowered(&joint.to_string());
    match kind {
        JointKind::Revolute => format!("τ{sub} (N·m)"),
        JointKind::Prismatic => format!("F{sub} (N)"),
    }
}

/// Why a figure was not drawn.
#[derive(Debug)]
pub enum PlotError {
    /// No samples, or no joints.
    NoSamples,
    /// A file name that ends in neither `.svg` nor `.png`.
    Format(String),
    /// The drawing backend failed (the system's words, from writing the file).
    Backend(String),
}

impl PlotError {
    /// What went wrong, in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        match self {
            PlotError::NoSamples => ReportMsg::NothingToDraw.text(lang),
            PlotError::Format(file) => ReportMsg::FigureFormat { file }.text(lang),
            PlotError::Backend(why) => why.clone(),
        }
    }
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for PlotError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        PlotError::Backend(e.to_string())
    }
}

/// Draws the figure to `path`: SVG for `.svg`, PNG for `.png`.
///
/// # Errors
/// Another extension, no samples, or the file cannot be written.
///
/// # Examples
/// ```
/// use nelab::{batch::profile, dynamics::Quintic, plot::draw};
/// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
/// let path = Quintic::new(vec![0.0, 0.0], vec![1.0, 0.5], 2.0).unwrap();
/// let file = std::env::temp_dir().join("nelab-doc-tau.svg");
/// draw(&profile(&robot, &path, 50), &robot.joint_kinds(), "planar2r", &file).unwrap();
/// assert!(std::fs::read_to_string(&file).unwrap().starts_with("<svg"));
/// ```
pub fn draw(samples: &[Sample], kinds: &[JointKind], title: &str, path: &Path) -> Result<(), PlotError> {
    if samples.is_empty() || kinds.is_empty() {
        return Err(PlotError::NoSamples);
    }
    // Registering twice is harmless; it only fails for a font that does not parse.
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let columns = kinds.len().min(3) as u32;
    let rows = kinds.len().div_ceil(3) as u32;
    let size = (420 * columns + 20, 300 * rows + 50);
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => figure(&SVGBackend::new(path, size).into_drawing_area(), samples, kinds, title, false),
        // The bitmap's glyphs do not stack combining marks: q̈ is spelt qdd there.
        Some("png") => figure(&BitMapBackend::new(path, size).into_drawing_area(), samples, kinds, title, true),
        _ => Err(PlotError::Format(path.display().to_string())),
    }
}

fn figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    samples: &[Sample],
    kinds: &[JointKind],
    title: &str,
    plain: bool,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let spell = |text: &str| if plain { text.replace("q̈", "qdd") } else { text.to_string() };
    root.fill(&WHITE)?;
    let root = root.titled(&spell(title), ("sans-serif", 20))?;
    let columns = kinds.len().min(3);
    let rows = kinds.len().div_ceil(3);
    let panels = root.split_evenly((rows, columns));
    let t_end = samples.last().map_or(1.0, |s| s.t).max(f64::MIN_POSITIVE);
    for (k, (panel, kind)) in panels.iter().zip(kinds).enumerate() {
        let values = samples.iter().flat_map(|s| CURVES.iter().map(move |c| (c.2)(s, k)));
        let (lo, hi) = values.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let pad = ((hi - lo) * 0.08).max(1e-9);
        let mut chart = ChartBuilder::on(panel)
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc(axis_label(*kind, k + 1))
            .light_line_style(RGBColor(245, 245, 245))
            .max_light_lines(2)
            .draw()?;
        for (name, color, value) in CURVES {
            let width = if name == "τ" { 2 } else { 1 };
            chart
                .draw_series(LineSeries::new(samples.iter().map(|s| (s.t, value(s, k))), color.stroke_width(width)))?
                .label(spell(name))
                .legend(move |(x, y)| Rectangle::new([(x, y - 1), (x + 16, y + 1)], color.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(RGBColor(180, 180, 180))
            .draw()?;
    }
    root.present()?;
    Ok(())
}
