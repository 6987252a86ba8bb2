//! The Coriolis matrix and the Christoffel symbols as the books print them: Spong's planar
//! elbow closed forms (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, §7.4:
//! h = −m₂ l₁ lc₂ sin q₂, C = [[h q̇₂, h(q̇₁ + q̇₂)], [−h q̇₁, 0]]), V = C q̇, and Ṁ − 2C
//! skew-symmetric — exactly, for every bundled arm of up to three links.

use nelab::derive::{christoffel, coriolis, skew_defects, split, tau_newton_euler};
use nelab::robot::{BUNDLED, RobotModel, resolve};
use nelab::symbolic::{Expr, ParseContext, parse};
use std::process::Command;

fn read(model: &RobotModel, text: &str) -> Expr {
    let ctx = ParseContext {
        parameters: model.parameters.iter().map(|p| p.name.clone()).collect(),
        joints: model.joint_kinds(),
    };
    parse(text, &ctx).unwrap_or_else(|e| panic!("{text}: {e:?}"))
}

/// The first three links of an arm, as `derive` does for the closed forms of 6-link arms.
fn small_arms() -> Vec<RobotModel> {
    BUNDLED.iter().map(|(id, _)| resolve(id).expect("bundled robots load")).filter(|m| m.dof() <= 3).collect()
}

#[test]
fn spongs_planar_elbow_coriolis_matrix_and_christoffel_symbols() {
    let model = resolve("planar2r-rods").expect("bundled");
    let mvg = split(&tau_newton_euler(&model));
    let gamma = christoffel(&mvg.m);
    let c = coriolis(&gamma);
    let h = "(-m2 l1 lc2 sin(q2))";
    let spong_c = [[format!("{h} qd2"), format!("{h} (qd1 + qd2)")], [format!("-{h} qd1"), "0".to_string()]];
    for i in 0..2 {
        for j in 0..2 {
            assert_eq!(c[i][j], read(&model, &spong_c[i][j]), "C{}{}", i + 1, j + 1);
        }
    }
    // Spong's c_ijk (the row of τ last) is Γ_kij here: c121 = c211 = c221 = h, c112 = −h, the rest 0.
    let spong = |i: usize, j: usize, k: usize| &gamma[k - 1][i - 1][j - 1];
    for (i, j, k, value) in
        [(1, 2, 1, h.to_string()), (2, 1, 1, h.into()), (2, 2, 1, h.into()), (1, 1, 2, format!("-{h}"))]
    {
        assert_eq!(*spong(i, j, k), read(&model, &value), "Spong's c{i}{j}{k}");
    }
    for (i, j, k) in [(1, 1, 1), (1, 2, 2), (2, 1, 2), (2, 2, 2)] {
        assert!(spong(i, j, k).is_zero(), "Spong's c{i}{j}{k} is 0");
    }
}

#[test]
fn v_is_c_times_qdot_and_m_dot_minus_2c_is_skew_for_every_small_arm() {
    let arms = small_arms();
    assert!(arms.len() >= 7, "the ≤ 3-link bundled arms were found: {}", arms.len());
    for model in arms {
        let mvg = split(&tau_newton_euler(&model));
        let n = mvg.m.len();
        let gamma = christoffel(&mvg.m);
        let c = coriolis(&gamma);
        for (i, (row, v)) in c.iter().zip(&mvg.v).enumerate() {
            let cq = row.iter().enumerate().fold(Expr::zero(), |acc, (j, cij)| acc + cij.clone() * Expr::qd(j + 1));
            assert_eq!(&cq, v, "{}: V{} = (C q̇){}", model.id, i + 1, i + 1);
        }
        assert_eq!(skew_defects(&mvg.m, &c), vec![], "{}: Ṁ − 2C is skew-symmetric", model.id);
        // The check can fail: C + S with S q̇ = 0 (S₁₁ = q̇₂, S₁₂ = −q̇₁) gives the same V but
        // is not skew, since S + Sᵀ ≠ 0. Skew-symmetry singles out the Christoffel choice.
        if n >= 2 {
            let mut other = c.clone();
            other[0][0] = other[0][0].clone() + Expr::qd(2);
            other[0][1] = other[0][1].clone() - Expr::qd(1);
            let cq = (0..n).fold(Expr::zero(), |acc, j| acc + other[0][j].clone() * Expr::qd(j + 1));
            assert_eq!(cq, mvg.v[0], "{}: the other C gives the same V", model.id);
            assert!(!skew_defects(&mvg.m, &other).is_empty(), "{}: the other C is not skew", model.id);
        }
    }
}

#[test]
fn derive_prints_the_definitions_the_check_and_the_json_fields() {
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("runs");
        assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).expect("text")
    };
    let text = run(&["derive", "planar2r-rods", "--form", "mvg", "--christoffel", "--coriolis"]);
    assert!(text.contains("Γᵢⱼₖ = ½ (∂Mᵢⱼ/∂qₖ + ∂Mᵢₖ/∂qⱼ − ∂Mⱼₖ/∂qᵢ)"), "{text}");
    assert!(text.contains("his cᵢⱼₖ is Γₖᵢⱼ here"), "{text}");
    assert!(text.contains("C₁₂ = −m₂ l₁ lc₂ s₂ (θ̇₁ + θ̇₂)"), "{text}");
    assert!(text.contains("check: Ṁ − 2C is skew-symmetric"), "{text}");
    let json: serde_json::Value = serde_json::from_str(&run(&[
        "derive",
        "planar3r",
        "--form",
        "mvg",
        "--coriolis",
        "--christoffel",
        "--format",
        "json",
    ]))
    .expect("JSON");
    for (field, rank) in [("M", 2), ("V", 1), ("G", 1), ("C", 2), ("Gamma", 3)] {
        let mut value = &json[field];
        for _ in 0..rank {
            assert_eq!(value.as_array().map(Vec::len), Some(3), "{field} is 3 wide at every level");
            value = &value[0];
        }
    }
    let latex = run(&["derive", "planar2r", "--form", "mvg", "--coriolis", "--format", "latex"]);
    assert!(latex.contains(r"C_{ij} = \sum_k") && latex.contains(r"\dot M - 2C \text{ is skew-symmetric"), "{latex}");
    let refused =
        Command::new(env!("CARGO_BIN_EXE_nelab")).args(["derive", "planar2r", "--coriolis"]).output().expect("runs");
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--coriolis goes with --form mvg"));
}
