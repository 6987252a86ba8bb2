//! The arm drawn in TikZ at a state: ⁰Pᵢ of frames {0} … {n} by forward kinematics, joined
//! by the links, the joints numbered, each frame's x and z axes labelled.
//!
//! The coordinates are written in frame {0}, in metres (`\coordinate (o2) at (x, y, z);`), and
//! TikZ projects them: a planar arm (every origin in the XY plane of {0}, every z parallel to
//! z₀) is seen from above its plane, any other arm from the stepper's 3-D view (azimuth −60°,
//! elevation 25°). So the source can be checked against the kinematics by reading it back.

use crate::dynamics::kinematics::{Pose, frames};
use crate::dynamics::{Convention, Robot};
use nalgebra::Vector3;
use std::fmt::Write;

/// The largest drawing, in centimetres: width and height.
const BOX_CM: (f64, f64) = (5.5, 5.0);

/// Where the camera looks from, in degrees: azimuth about z₀ and elevation above its XY plane.
fn view(poses: &[Pose<f64>]) -> (f64, f64) {
    let planar = poses.iter().all(|p| p.origin.z.abs() < 1e-9 && p.rotation[(2, 2)].abs() > 1.0 - 1e-9);
    if planar { (-90.0, 90.0) } else { (-60.0, 25.0) }
}

/// (right, up) of a point p of {0} seen from (azimuth a, elevation e): right = (−sin a, cos a, 0),
/// up = (−sin e cos a, −sin e sin a, cos e), as the stepper's camera projects.
fn project((azimuth, elevation): (f64, f64), p: &Vector3<f64>) -> (f64, f64) {
    let (sa, ca) = azimuth.to_radians().sin_cos();
    let (se, ce) = elevation.to_radians().sin_cos();
    (-sa * p.x + ca * p.y, -se * ca * p.x - se * sa * p.y + ce * p.z)
}

/// The unit vector from {0}'s origin toward the camera.
fn toward_camera((azimuth, elevation): (f64, f64)) -> Vector3<f64> {
    let (sa, ca) = azimuth.to_radians().sin_cos();
    let (se, ce) = elevation.to_radians().sin_cos();
    Vector3::new(ce * ca, ce * sa, se)
}

/// A number for TikZ: four decimals, no `-0`.
fn num(x: f64) -> String {
    let s = format!("{x:.4}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { "0".into() } else { s }
}

fn point(p: &Vector3<f64>) -> String {
    format!("({}, {}, {})", num(p.x), num(p.y), num(p.z))
}

/// The arm at joint values `q` as a `tikzpicture` (TikZ only, no library).
pub fn tikz(robot: &Robot<f64>, q: &[f64]) -> String {
    let poses = frames(robot, q);
    let camera = view(&poses);
    let reach = poses.iter().map(|p| p.origin.norm()).fold(0.0, f64::max).max(0.1);
    let axis = 0.22 * reach;
    let tip = |p: &Pose<f64>, k: usize| p.origin + p.rotation.column(k) * axis;
    let mut seen: Vec<(f64, f64)> = Vec::new();
    for p in &poses {
        for v in [p.origin, tip(p, 0), tip(p, 2)] {
            seen.push(project(camera, &v));
        }
    }
    let span = |f: fn(&(f64, f64)) -> f64| {
        let (lo, hi) = seen.iter().map(f).fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
        (hi - lo).max(1e-3)
    };
    let scale = (BOX_CM.0 / span(|p| p.0)).min(BOX_CM.1 / span(|p| p.1));
    let unit = |v: Vector3<f64>| {
        let (x, y) = project(camera, &v);
        format!("({}cm, {}cm)", num(scale * x), num(scale * y))
    };
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\\begin{{tikzpicture}}[x={{{}}}, y={{{}}}, z={{{}}}, >=stealth, line cap=round]",
        unit(Vector3::x()),
        unit(Vector3::y()),
        unit(Vector3::z())
    );
    let _ = writeln!(out, "% the origins of frames {{0}} ... {{{}}} in {{0}} (m)", poses.len() - 1);
    for (i, p) in poses.iter().enumerate() {
        let _ = writeln!(out, "\\coordinate (o{i}) at {};", point(&p.origin));
    }
    let chain: Vec<String> = (0..poses.len()).map(|i| format!("(o{i})")).collect();
    let _ = writeln!(out, "\\draw[line width=2.2pt, black!45] {};", chain.join(" -- "));
    let _ = writeln!(out, "\\fill[black!70] (o0) ++(-0.35cm, -0.12cm) rectangle ++(0.7cm, -0.12cm);");
    for (i, p) in poses.iter().enumerate() {
        let _ = writeln!(
            out,
            "\\draw[->, thick, red!75!black] (o{i}) -- {} node[pos=1.15, font=\\scriptsize] {{$x_{{{i}}}$}};",
            point(&tip(p, 0))
        );
        let (zx, zy) = project(camera, &p.rotation.column(2).into_owned());
        if zx.hypot(zy) > 0.3 {
            let _ = writeln!(
                out,
                "\\draw[->, thick, blue!75!black] (o{i}) -- {} node[pos=1.15, font=\\scriptsize] {{$z_{{{i}}}$}};",
                point(&tip(p, 2))
            );
        } else {
            // z seen end-on: out of the page (⊙) or into it (⊗).
            let toward = toward_camera(camera);
            let mark = if p.rotation.column(2).dot(&toward) >= 0.0 { r"\odot" } else { r"\otimes" };
            let _ = writeln!(
                out,
                "\\node[blue!75!black, font=\\scriptsize, below right] at (o{i}) {{${mark}\\,z_{{{i}}}$}};"
            );
        }
        let _ = writeln!(out, "\\node[font=\\scriptsize, above left] at (o{i}) {{$\\{{{i}\\}}$}};");
    }
    let mut placed: Vec<(f64, f64)> = Vec::new();
    for j in 1..poses.len() {
        // Joint j moves about (or along) z_{j-1} in standard DH, z_j in Craig's; joints that
        // meet at one point (a wrist) are set side by side.
        let at = if robot.convention == Convention::Standard { j - 1 } else { j };
        let here = project(camera, &poses[at].origin);
        let beside = placed.iter().filter(|p| (p.0 - here.0).hypot(p.1 - here.1) * scale < 0.3).count();
        placed.push(here);
        let _ = writeln!(
            out,
            "\\node[circle, draw, fill=white, inner sep=0.8pt, font=\\tiny, xshift={}cm] at (o{at}) {{{j}}};",
            num(0.32 * beside as f64)
        );
    }
    let _ = writeln!(out, "\\end{{tikzpicture}}");
    out
}
