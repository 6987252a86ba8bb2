//! The bundled lessons (`lessons/{pt,en}/NN-slug.md`): every file parses, every lesson exists in
//! both languages with the same structure, every reference resolves (robots, steps of the
//! stepper, joint states, sections and equations of the notes), every exercise answer is graded
//! correct by the homework checker, and the topics the course requires are all covered.
//!
//! Sections: a lesson's `section` is a section of the notes ("1", "1.1", "2", "3", "4", "4.1",
//! "4.1.1" … "4.1.4", "4.2", "4.2.1", "4.2.2", "4.3", "4.4", "4.4.1", "4.4.2") or, for a lesson
//! that follows none, what it is: "example" (a robot worked end to end), "appendix" (DH
//! conventions, gravity, errata, Craig ch. 6) or "exercise". See [`NOTES_SECTIONS`] and `lesson::KINDS`; `nelab lesson`
//! writes § only before a section of the notes.

use nelab::dynamics::{JointState, Phase, Quantity, Trace, trace};
use nelab::robot::{RobotModel, resolve};
use nelab::symbolic::{ParseContext, parse};
use nelab::teach::check::{check, target};
use nelab::teach::lesson::{KINDS, Lesson, LessonStep, lessons};
use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// `nelab ARGS…`'s standard output; the command must succeed.
fn nelab(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).env("NO_COLOR", "1").output().expect("runs");
    assert!(out.status.success(), "nelab {}: {}", args.join(" "), String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// The notes' sections, as their headings number them (the notes' own table of contents).
const NOTES_SECTIONS: &[&str] = &[
    "1", "1.1", "2", "3", "4", "4.1", "4.1.1", "4.1.2", "4.1.3", "4.1.4", "4.2", "4.2.1", "4.2.2", "4.3", "4.4",
    "4.4.1", "4.4.2",
];

/// The topics the course must cover, each by the id of the lesson that does.
const REQUIRED: &[(&str, &str)] = &[
    ("equations", "§1 Newton's and Euler's equations (1)–(2), Euler in the link frame (§1.1)"),
    ("linear-acceleration", "§2 linear acceleration, eqs (3)–(8)"),
    ("angular-acceleration", "§3 angular acceleration, eqs (9)–(10)"),
    ("forward", "§4.1 forward iterations, revolute (11)–(13), prismatic (14)–(16), centre of mass (17)"),
    ("backward", "§4.2 backward iterations (18)–(23)"),
    ("procedure", "§4.3–4.4 the whole procedure: initialization, forward, backward"),
    ("gravity", "gravity through v̇₀ = −g"),
    ("dh", "standard vs modified DH: planar2r vs planar2r-mdh"),
    ("errata", "the notes' slips"),
    ("planar2r", "a planar 2R worked end to end (Craig Example 6.6)"),
    ("stanford", "the Stanford arm with its prismatic joint 3"),
    ("inertia", "the inertia tensor: parallel axes, principal axes, ᶜI in another frame (Craig §6.3)"),
    ("structure", "τ = M q̈ + V + G: M symmetric positive definite, Ṁ − 2C skew, the bridge to Lagrange"),
];

/// Lessons that must have more than one exercise (at least this many).
const MANY_EXERCISES: &[(&str, usize)] = &[("forward", 4), ("backward", 4), ("planar2r", 4), ("stanford", 4)];

fn all() -> Vec<Lesson> {
    let all = lessons().unwrap_or_else(|e| panic!("a lesson does not parse: {e}"));
    assert!(!all.is_empty(), "no lessons are bundled (lessons/*/*.md)");
    all
}

fn model(name: &str, place: &str) -> RobotModel {
    resolve(name).unwrap_or_else(|e| panic!("{place}: robot `{name}` does not resolve: {e}"))
}

/// A step's q, q̇ or q̈ values: numbers or expressions over pi and the robot's parameters.
fn values(model: &RobotModel, values: &[toml::Value], what: &str, place: &str) -> Vec<f64> {
    assert_eq!(
        values.len(),
        model.dof(),
        "{place}: {what} has {} values, `{}` has {} joints",
        values.len(),
        model.id,
        model.dof()
    );
    let ctx = ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: vec![] };
    values
        .iter()
        .map(|v| match v {
            toml::Value::Integer(k) => *k as f64,
            toml::Value::Float(x) => *x,
            toml::Value::String(s) => {
                let e = parse(s, &ctx).unwrap_or_else(|e| panic!("{place}: {what} value `{s}`: {e}"));
                let x = model.evaluate(&e);
                assert!(x.is_finite(), "{place}: {what} value `{s}` is not a number");
                x
            }
            other => panic!("{place}: {what} value {other} is neither a number nor an expression"),
        })
        .collect()
}

/// The robot and the state a step is shown at: its own, else the lesson's robot and default state.
fn step_setup(lesson: &Lesson, step: &LessonStep, place: &str) -> (RobotModel, JointState<f64>) {
    let model = model(step.robot.as_deref().unwrap_or(&lesson.robot), place);
    let mut state = model.default_state();
    if let Some(q) = &step.q {
        state.q = values(&model, q, "q", place);
    }
    if let Some(qd) = &step.qd {
        state.qd = values(&model, qd, "qd", place);
    }
    if let Some(qdd) = &step.qdd {
        state.qdd = values(&model, qdd, "qdd", place);
    }
    (model, state)
}

fn has_step(trace: &Trace<f64>, step: &LessonStep) -> bool {
    trace.steps.iter().any(|s| s.phase == step.phase && s.link == step.link && s.quantity == step.quantity)
}

#[test]
fn every_lesson_parses_and_names_its_file() {
    for lesson in all() {
        let place = &lesson.file;
        assert!(lesson.lang == "pt" || lesson.lang == "en", "{place}: lang `{}` is neither pt nor en", lesson.lang);
        let expected_dir = format!("lessons/{}/", lesson.lang);
        assert!(
            place.starts_with(&expected_dir),
            "{place}: lang = \"{}\" but the file is not in {expected_dir}",
            lesson.lang
        );
        let name = place.trim_start_matches(&expected_dir);
        let prefix = format!("{:02}-", lesson.order);
        assert!(
            name.starts_with(&prefix) && std::path::Path::new(name).extension().is_some_and(|e| e == "md"),
            "{place}: a lesson of order {} is named lessons/{}/{prefix}slug.md",
            lesson.order,
            lesson.lang
        );
        assert!(!lesson.title.trim().is_empty(), "{place}: empty title");
        assert!(!lesson.body.trim().is_empty(), "{place}: empty text");
        assert!(!lesson.exercises.is_empty(), "{place}: a lesson has at least one exercise");
        assert!(!lesson.steps.is_empty(), "{place}: a lesson binds at least one step of the stepper");
    }
}

#[test]
fn every_lesson_exists_in_both_languages_with_the_same_structure() {
    let all = all();
    let mut by_id: BTreeMap<&str, BTreeMap<&str, &Lesson>> = BTreeMap::new();
    for lesson in &all {
        let previous = by_id.entry(&lesson.id).or_default().insert(&lesson.lang, lesson);
        assert!(previous.is_none(), "{}: a second `{}` lesson in {}", lesson.file, lesson.id, lesson.lang);
    }
    let mut orders = BTreeSet::new();
    for (id, langs) in &by_id {
        let (Some(pt), Some(en)) = (langs.get("pt"), langs.get("en")) else {
            panic!("lesson `{id}` must exist in pt and en; it exists in {:?}", langs.keys().collect::<Vec<_>>());
        };
        let pair = format!("{} / {}", pt.file, en.file);
        assert_eq!(pt.order, en.order, "{pair}: order");
        assert_eq!(pt.section, en.section, "{pair}: section");
        assert_eq!(pt.robot, en.robot, "{pair}: robot");
        assert_eq!(pt.equations, en.equations, "{pair}: equations");
        assert_eq!(pt.steps.len(), en.steps.len(), "{pair}: number of steps");
        for (k, (a, b)) in pt.steps.iter().zip(&en.steps).enumerate() {
            let shape = |s: &LessonStep| {
                (s.phase, s.link, s.quantity, s.robot.clone(), s.q.clone(), s.qd.clone(), s.qdd.clone())
            };
            assert_eq!(shape(a), shape(b), "{pair}: step {} differs between the languages", k + 1);
        }
        assert_eq!(pt.exercises.len(), en.exercises.len(), "{pair}: number of exercises");
        for (a, b) in pt.exercises.iter().zip(&en.exercises) {
            let shape = |e: &nelab::teach::lesson::Exercise| {
                (e.id.clone(), e.robot.clone(), e.quantity.clone(), e.answer.clone())
            };
            assert_eq!(shape(a), shape(b), "{pair}: exercise `{}` differs between the languages", a.id);
        }
        let ids: BTreeSet<&str> = pt.exercises.iter().map(|e| e.id.as_str()).collect();
        assert_eq!(ids.len(), pt.exercises.len(), "{pair}: two exercises share an id");
        assert!(orders.insert(pt.order), "{pair}: another lesson has order {}", pt.order);
    }
}

#[test]
fn sections_and_equations_are_the_notes() {
    for lesson in all() {
        let place = &lesson.file;
        let kinds: Vec<&str> = KINDS.iter().map(|(word, _)| *word).collect();
        assert!(
            NOTES_SECTIONS.contains(&lesson.section.as_str()) || kinds.contains(&lesson.section.as_str()),
            "{place}: section `{}` is neither a section of the notes ({}) nor one of {}",
            lesson.section,
            NOTES_SECTIONS.join(", "),
            kinds.join(", ")
        );
        assert!(!lesson.equations.is_empty(), "{place}: name the notes' equations the lesson explains");
        for &e in &lesson.equations {
            assert!((1..=23).contains(&e), "{place}: the notes number their equations 1–23, not {e}");
        }
        let mut sorted = lesson.equations.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted, lesson.equations, "{place}: equations in increasing order, each once");
    }
}

#[test]
fn every_step_is_a_step_of_its_robots_trace() {
    for lesson in all() {
        for (k, step) in lesson.steps.iter().enumerate() {
            let place = format!("{} step {}", lesson.file, k + 1);
            assert!(!step.text.trim().is_empty(), "{place}: say something about the step");
            let (model, state) = step_setup(&lesson, step, &place);
            let trace = trace(&model.numeric(), &state);
            assert!(
                has_step(&trace, step),
                "{place}: `{}` has no {:?} step of link {} computing {}",
                model.id,
                step.phase,
                step.link,
                step.quantity.name()
            );
        }
    }
}

#[test]
fn every_exercise_answer_is_graded_correct() {
    for lesson in all() {
        for exercise in &lesson.exercises {
            let place = format!("{} exercise `{}`", lesson.file, exercise.id);
            assert!(!exercise.prompt.trim().is_empty(), "{place}: empty prompt");
            let model = model(exercise.robot.as_deref().unwrap_or(&lesson.robot), &place);
            let target = target(&exercise.quantity).unwrap_or_else(|e| panic!("{place}: {e}"));
            let outcome = check(&model, target, &exercise.answer).unwrap_or_else(|e| panic!("{place}: {e}"));
            assert!(
                outcome.equal(),
                "{place}: the checker rejects the answer `{}`:\n{}",
                exercise.answer,
                outcome.text(nelab::i18n::Lang::En)
            );
        }
    }
}

#[test]
fn the_required_topics_are_covered() {
    let all = all();
    let by_id = |id: &str| -> Vec<&Lesson> { all.iter().filter(|l| l.id == id).collect() };
    for (id, topic) in REQUIRED {
        assert_eq!(by_id(id).len(), 2, "no lesson `{id}` in pt and en for the required topic: {topic}");
    }
    for (id, min) in MANY_EXERCISES {
        for lesson in by_id(id) {
            assert!(lesson.exercises.len() >= *min, "{}: at least {min} exercises", lesson.file);
        }
    }
    let robot_of = |l: &Lesson, s: &LessonStep| s.robot.clone().unwrap_or_else(|| l.robot.clone());
    for lesson in by_id("forward") {
        // Steps on planar2r, and on the Stanford arm's prismatic joint 3 (eqs 14–16).
        assert!(lesson.steps.iter().any(|s| robot_of(lesson, s) == "planar2r"), "{}: steps on planar2r", lesson.file);
        for quantity in [Quantity::Omega, Quantity::OmegaDot, Quantity::VDot] {
            assert!(
                lesson.steps.iter().any(|s| robot_of(lesson, s) == "stanford" && s.link == 3 && s.quantity == quantity),
                "{}: a {} step on the prismatic joint 3 of `stanford`",
                lesson.file,
                quantity.name()
            );
        }
    }
    for lesson in by_id("backward") {
        assert!(lesson.steps.iter().any(|s| s.quantity == Quantity::Tau), "{}: a τ step", lesson.file);
    }
    for lesson in by_id("dh") {
        let robots: BTreeSet<String> = lesson.steps.iter().map(|s| robot_of(lesson, s)).collect();
        assert!(
            robots.contains("planar2r") && robots.contains("planar2r-mdh"),
            "{}: steps on planar2r and planar2r-mdh",
            lesson.file
        );
    }
    for lesson in by_id("stanford") {
        let prismatic = lesson.steps.iter().filter(|s| s.link == 3 && robot_of(lesson, s).starts_with("stanford"));
        assert!(prismatic.count() >= 3, "{}: steps on the prismatic joint 3", lesson.file);
        assert!(
            lesson.exercises.iter().any(|e| e.quantity == "tau3"),
            "{}: an exercise on the force of the prismatic joint, eq (23)",
            lesson.file
        );
    }
    let order = |id: &str| by_id(id).first().map_or(0, |l| l.order);
    for example in ["planar2r", "stanford"] {
        assert!(order("dh") < order(example), "the DH lesson comes before the worked example `{example}`");
    }
    for id in ["equations", "linear-acceleration"] {
        // Their exercises carry g: gravity as ⁰v̇₀ = −g is said before they are asked.
        for lesson in by_id(id) {
            let exercises_use_g = lesson.exercises.iter().any(|e| e.answer.contains('g'));
            assert!(exercises_use_g, "{}: the exercises use gravity", lesson.file);
            assert!(
                lesson.body.contains("⁰v̇₀ = −g") && lesson.body.contains("--gravity 0,0,0"),
                "{}: explain gravity before the exercises use it",
                lesson.file
            );
        }
    }
    for id in ["inertia", "structure"] {
        for lesson in by_id(id) {
            let heading = if lesson.lang == "pt" { "## Perguntas conceituais" } else { "## Conceptual questions" };
            assert!(lesson.body.contains(heading), "{}: conceptual questions, not only numeric ones", lesson.file);
        }
    }
    for lesson in by_id("structure") {
        assert!(
            lesson.body.contains("--method lagrange") && lesson.body.contains("Ṁ − 2C"),
            "{}: the Lagrange bridge and Ṁ − 2C",
            lesson.file
        );
    }
    for lesson in by_id("gravity") {
        assert!(
            lesson.body.contains("--gravity 0,0,0"),
            "{}: show how to reproduce the notes (no gravity)",
            lesson.file
        );
    }
}

/// The worked 2R binds every step of the recursion, in the order of the trace.
#[test]
fn the_worked_planar_arm_walks_the_whole_recursion() {
    let worked: Vec<Lesson> = all().into_iter().filter(|l| l.id == "planar2r").collect();
    assert_eq!(worked.len(), 2, "the worked planar2r lesson, in pt and en");
    for lesson in &worked {
        let model = model(&lesson.robot, &lesson.file);
        let trace = trace(&model.numeric(), &model.default_state());
        let walked: Vec<(Phase, usize, Quantity)> = lesson
            .steps
            .iter()
            .filter(|s| s.robot.as_deref().is_none_or(|r| r == "planar2r"))
            .map(|s| (s.phase, s.link, s.quantity))
            .collect();
        let recursion: Vec<(Phase, usize, Quantity)> =
            trace.steps.iter().map(|s| (s.phase, s.link, s.quantity)).collect();
        assert_eq!(walked, recursion, "{}: bind every step of the planar2r trace, in order", lesson.file);
    }
}

/// The errata lesson names each slip as the notes print it.
#[test]
fn the_errata_lesson_quotes_each_slip() {
    let slips = [
        ("ⁱ⁻ⁱẐᵢ₋ᵢ", "the axis written with i−i for i−1 (§4.1.1, §4.4.1)"),
        ("⁰ωᵢ × ᶜⁱI ⁱωᵢ", "⁰ωᵢ in the last line of §1.1"),
        ("ⁿ⁺¹fₙ₊₁", "the gripper load (§4.4)"),
        ("ⁱ⁻¹ω̇ᵢ × ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ", "the mixed frames before eq (13) (§4.1.2)"),
    ];
    let errata: Vec<Lesson> = all().into_iter().filter(|l| l.id == "errata").collect();
    assert_eq!(errata.len(), 2, "the errata lesson, in pt and en");
    for lesson in &errata {
        for (text, slip) in slips {
            assert!(lesson.body.contains(text), "{}: quote `{text}`: {slip}", lesson.file);
        }
    }
}

/// Equations are written in Unicode, as on the board, and the texts have a reasonable length.
#[test]
fn texts_are_unicode_and_of_a_reasonable_length() {
    for lesson in all() {
        let place = &lesson.file;
        for bad in ["$", "\\dot", "\\omega", "\\frac", "^{", "_{"] {
            assert!(!lesson.body.contains(bad), "{place}: `{bad}`: write the equations in Unicode (ⁱω̇ᵢ = …)");
        }
        let words = lesson.body.split_whitespace().count()
            + lesson.steps.iter().map(|s| s.text.split_whitespace().count()).sum::<usize>();
        assert!((250..=2500).contains(&words), "{place}: {words} words; a lesson has a few hundred to ~1500");
    }
}

/// A step's phase and quantity are typed: a lesson that names neither is refused when it is
/// read, naming the file, the wrong name and the right ones.
#[test]
fn a_step_naming_no_quantity_is_refused_when_the_lesson_is_read() {
    let text = |phase: &str, quantity: &str| {
        format!(
            "+++\nid = \"x\"\nlang = \"en\"\ntitle = \"x\"\nsection = \"4.1\"\nrobot = \"planar2r\"\norder = 1\n\n[[steps]]\nphase = \"{phase}\"\nlink = 1\nquantity = \"{quantity}\"\ntext = \"…\"\n+++\nbody\n"
        )
    };
    let good = nelab::teach::lesson::parse_lesson("x.md", &text("forward", "omega_dot")).expect("a good step reads");
    assert_eq!((good.steps[0].phase, good.steps[0].quantity), (Phase::Forward, Quantity::OmegaDot));
    for (phase, quantity, wrong, right) in
        [("forward", "omegaa", "omegaa", "omega_dot"), ("forwards", "omega", "forwards", "backward")]
    {
        let e = nelab::teach::lesson::parse_lesson("x.md", &text(phase, quantity)).expect_err("refused").to_string();
        assert!(e.starts_with("x.md: front matter: "), "{e}");
        assert!(e.contains(wrong) && e.contains(right), "names `{wrong}` and the right names: {e}");
    }
}

/// build.rs refuses a lesson whose step names no phase or quantity; its two lists are the
/// names the types read.
#[test]
fn the_build_checks_steps_against_the_names_the_types_read() {
    let build = include_str!("../build.rs");
    let list = |name: &str| -> Vec<String> {
        let line = build.lines().find(|l| l.starts_with(&format!("const {name}"))).expect("the list in build.rs");
        line.split('"').skip(1).step_by(2).map(str::to_string).collect()
    };
    let phases: Vec<String> =
        [Phase::Init, Phase::Forward, Phase::Backward].iter().map(|p| p.name().to_string()).collect();
    let quantities: Vec<String> = Quantity::ALL.iter().map(|q| q.name().to_string()).collect();
    assert_eq!(list("PHASES"), phases);
    assert_eq!(list("QUANTITIES"), quantities);
}

/// `nelab lesson` lists every lesson with § only before a section of the notes; the others
/// are labelled by what they are, in words of the reader's language.
#[test]
fn the_lesson_list_has_no_pseudo_section_label() {
    let words = [("pt", ["exemplo", "apêndice", "exercício"]), ("en", ["example", "appendix", "exercise"])];
    for (lang, kinds) in words {
        let list = nelab(&["lesson", "--lang", lang]);
        let lessons: Vec<Lesson> = all().into_iter().filter(|l| l.lang == lang).collect();
        for lesson in &lessons {
            let line = list
                .lines()
                .find(|l| l.split_whitespace().next() == Some(lesson.id.as_str()))
                .unwrap_or_else(|| panic!("{lang}: `{}` is not listed:\n{list}", lesson.id));
            let label = line.split_whitespace().nth(1).unwrap_or("");
            match label.strip_prefix('§') {
                Some(section) => {
                    assert!(NOTES_SECTIONS.contains(&section), "{lang}: `{label}` is no section of the notes: {line}");
                }
                None => assert!(
                    kinds.contains(&label),
                    "{lang}: `{label}` is neither § of the notes nor one of {kinds:?}: {line}"
                ),
            }
        }
        for (word, lesson) in
            [(kinds[0], "planar2r"), (kinds[1], "errata"), (kinds[2], "verify"), (kinds[1], "gravity")]
        {
            let line = list.lines().find(|l| l.split_whitespace().next() == Some(lesson)).expect("listed");
            assert!(line.contains(word), "{lang}: `{lesson}` is labelled {word}: {line}");
        }
        let heading = nelab(&["lesson", "stanford", "--lang", lang]);
        assert!(
            !heading.lines().next().unwrap_or("").contains('§'),
            "{lang}: an example's heading has no §: {heading}"
        );
    }
}

/// Each line of a lesson's printed step list names the robot that step runs on (the lesson's
/// or the step's own), and its phase in the reader's language.
#[test]
fn each_printed_step_names_its_robot() {
    let phases = [
        (
            "pt",
            [
                (Phase::Init, "inicialização"),
                (Phase::Forward, "iteração direta"),
                (Phase::Backward, "iteração reversa"),
            ],
        ),
        ("en", [(Phase::Init, "initialization"), (Phase::Forward, "forward"), (Phase::Backward, "backward")]),
    ];
    for (lang, words) in phases {
        for lesson in all().into_iter().filter(|l| l.lang == lang) {
            let text = nelab(&["lesson", &lesson.id, "--lang", lang]);
            for (k, step) in lesson.steps.iter().enumerate() {
                let prefix = format!("{}. [", k + 1);
                let line = text
                    .lines()
                    .find(|l| l.starts_with(&prefix))
                    .unwrap_or_else(|| panic!("{}: no printed step {}", lesson.file, k + 1));
                let robot = step.robot.as_deref().unwrap_or(&lesson.robot);
                let bracket = line.split(']').next().unwrap_or("");
                assert!(
                    bracket.ends_with(&format!(" {robot}")),
                    "{}: printed step {} runs on {robot}: {line}",
                    lesson.file,
                    k + 1
                );
                let word = words.iter().find(|(p, _)| *p == step.phase).map_or("", |(_, w)| *w);
                assert!(bracket.contains(word), "{}: step {} says {word}: {line}", lesson.file, k + 1);
                assert!(
                    bracket.contains(&format!("i = {}", step.link)),
                    "{}: step {} link: {line}",
                    lesson.file,
                    k + 1
                );
            }
        }
    }
    let forward = nelab(&["lesson", "forward", "--lang", "pt"]);
    assert!(forward.contains("robô stanford]") && forward.contains("robô planar2r]"), "{forward}");
    assert!(!forward.contains("[forward"), "the pt lesson's step list is in Portuguese: {forward}");
}
