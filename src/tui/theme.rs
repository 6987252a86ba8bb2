//! Colours for a lecture hall: `dark`, `light` and `high-contrast`, each with its own
//! background, so the arm and the text keep their contrast on any projector (every colour
//! against its background ≥ 4.5 : 1, WCAG's ratio; `tests/tui_present.rs` computes it).
//! Links are a colour of their own, never bright white or dark grey alone.
//!
//! With `NO_COLOR` set, crossterm drops every colour; the highlights then keep reverse video
//! and bold, which need none.

use ratatui::style::{Color, Modifier, Style};

/// The themes, in the order `c` cycles them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ThemeName {
    #[default]
    /// Light text on a dark background.
    Dark,
    /// Dark text on a light background (a projector in a lit room).
    Light,
    /// Saturated colours (cyan, yellow, magenta, green) on black, bold: for a washed-out projector.
    HighContrast,
}

/// The name `--theme` takes: `dark`, `light`, `high-contrast`.
impl std::fmt::Display for ThemeName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ThemeName::Dark => "dark",
            ThemeName::Light => "light",
            ThemeName::HighContrast => "high-contrast",
        })
    }
}

impl ThemeName {
    /// Every theme, in the order `c` cycles them.
    pub const ALL: [ThemeName; 3] = [ThemeName::Dark, ThemeName::Light, ThemeName::HighContrast];

    /// The next theme in the cycle.
    pub fn next(self) -> ThemeName {
        match self {
            ThemeName::Dark => ThemeName::Light,
            ThemeName::Light => ThemeName::HighContrast,
            ThemeName::HighContrast => ThemeName::Dark,
        }
    }
}

/// Every colour the stepper draws with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Theme {
    /// The background.
    pub background: Color,
    /// Body text.
    pub text: Color,
    /// Secondary text: labels, hints (still ≥ 4.5 : 1).
    pub dim: Color,
    /// The current link, titles of active panes, notices.
    pub accent: Color,
    /// The arm's links.
    pub link: Color,
    /// Force arrows (f).
    pub force: Color,
    /// Moment arrows (n).
    pub moment: Color,
    /// The x, y, z axes.
    pub axes: [Color; 3],
    /// A step's result.
    pub result: Color,
    /// Errors.
    pub error: Color,
    /// The robot's id, code.
    pub code: Color,
    /// The current cell and the selected line: text on this background.
    pub highlight_fg: Color,
    /// The highlight's background.
    pub highlight_bg: Color,
    /// Added to everything (bold for high contrast).
    pub weight: Modifier,
    /// `NO_COLOR`: highlights by reverse video.
    pub no_color: bool,
}

impl Theme {
    /// The theme `name`, or no colours at all (`NO_COLOR`).
    pub fn of(name: ThemeName, no_color: bool) -> Theme {
        let rgb = Color::Rgb;
        match name {
            ThemeName::Dark => Theme {
                background: rgb(18, 18, 18),
                text: rgb(230, 230, 230),
                dim: rgb(165, 165, 165),
                accent: rgb(255, 200, 40),
                link: rgb(120, 190, 255),
                force: rgb(255, 120, 255),
                moment: rgb(0, 215, 225),
                axes: [rgb(255, 95, 95), rgb(90, 215, 90), rgb(110, 150, 255)],
                result: rgb(90, 230, 130),
                error: rgb(255, 110, 110),
                code: rgb(0, 215, 225),
                highlight_fg: rgb(0, 0, 0),
                highlight_bg: rgb(255, 200, 40),
                weight: Modifier::empty(),
                no_color,
            },
            ThemeName::Light => Theme {
                background: rgb(255, 255, 255),
                text: rgb(20, 20, 20),
                dim: rgb(85, 85, 85),
                accent: rgb(165, 75, 0),
                link: rgb(0, 60, 150),
                force: rgb(160, 0, 160),
                moment: rgb(0, 105, 125),
                axes: [rgb(190, 0, 0), rgb(0, 120, 0), rgb(0, 60, 210)],
                result: rgb(0, 115, 40),
                error: rgb(190, 0, 0),
                code: rgb(0, 105, 125),
                highlight_fg: rgb(0, 0, 0),
                highlight_bg: rgb(255, 205, 60),
                weight: Modifier::empty(),
                no_color,
            },
            ThemeName::HighContrast => Theme {
                background: rgb(0, 0, 0),
                text: rgb(255, 255, 255),
                dim: rgb(220, 220, 220),
                accent: rgb(255, 255, 0),
                link: rgb(0, 255, 255),
                force: rgb(255, 90, 255),
                moment: rgb(120, 255, 120),
                axes: [rgb(255, 90, 90), rgb(0, 255, 0), rgb(110, 170, 255)],
                result: rgb(0, 255, 0),
                error: rgb(255, 100, 100),
                code: rgb(0, 255, 255),
                highlight_fg: rgb(0, 0, 0),
                highlight_bg: rgb(255, 255, 0),
                weight: Modifier::BOLD,
                no_color,
            },
        }
    }

    /// Every colour drawn on the background, with its role (for the contrast test).
    pub fn foregrounds(&self) -> Vec<(&'static str, Color)> {
        let mut v = vec![
            ("text", self.text),
            ("dim", self.dim),
            ("accent", self.accent),
            ("link", self.link),
            ("force", self.force),
            ("moment", self.moment),
            ("result", self.result),
            ("error", self.error),
            ("code", self.code),
        ];
        v.extend(["x", "y", "z"].into_iter().zip(self.axes));
        v
    }

    /// The whole screen's colours.
    pub fn base(&self) -> Style {
        Style::new().fg(self.text).bg(self.background).add_modifier(self.weight)
    }

    /// `color` as the foreground, with the theme's weight.
    pub fn fg(&self, color: Color) -> Style {
        Style::new().fg(color).add_modifier(self.weight)
    }

    /// Secondary text.
    pub fn dim(&self) -> Style {
        self.fg(self.dim)
    }

    /// The accent.
    pub fn accent(&self) -> Style {
        self.fg(self.accent)
    }

    /// The current cell, the selected line, the text being typed.
    pub fn highlight(&self) -> Style {
        let s = Style::new().fg(self.highlight_fg).bg(self.highlight_bg).add_modifier(Modifier::BOLD);
        if self.no_color { s.add_modifier(Modifier::REVERSED) } else { s }
    }

    /// The current link and row label: colour and, without colours, underlined.
    pub fn current(&self) -> Style {
        let s = self.accent().add_modifier(Modifier::BOLD);
        if self.no_color { s.add_modifier(Modifier::UNDERLINED) } else { s }
    }
}

/// The relative luminance of an sRGB colour (WCAG 2), `None` for a colour without RGB.
pub fn luminance(color: Color) -> Option<f64> {
    let Color::Rgb(r, g, b) = color else { return None };
    let channel = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.039_28 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    Some(0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b))
}

/// The contrast ratio (L₁ + 0.05) / (L₂ + 0.05) of two colours, the lighter on top.
pub fn contrast(a: Color, b: Color) -> Option<f64> {
    let (la, lb) = (luminance(a)?, luminance(b)?);
    Some((la.max(lb) + 0.05) / (la.min(lb) + 0.05))
}
