//! The stepper's words in Portuguese, in the notes' terms.

use crate::dynamics::{Convention, JointKind, Law, Phase};
use crate::i18n::{HelpKey, LoadKind, Msg};

impl crate::i18n::Pt for Msg<'_> {
    #[expect(clippy::too_many_lines, reason = "one exhaustive match: a message missing here does not compile")]
    fn pt(&self) -> String {
        match *self {
            Msg::Phase(Phase::Init) => "inicialização".to_string(),
            Msg::Phase(Phase::Forward) => "iteração direta".to_string(),
            Msg::Phase(Phase::Backward) => "iteração reversa".to_string(),
            Msg::Convention(Convention::Standard) => "padrão".to_string(),
            Msg::Convention(Convention::Modified) => "modificada".to_string(),
            Msg::Craig(c) => craig(c).to_string(),
            Msg::Dh(Convention::Standard) => "DH padrão".to_string(),
            Msg::Dh(Convention::Modified) => "DH modificada".to_string(),
            Msg::Joint(JointKind::Revolute) => "rotacional".to_string(),
            Msg::Joint(JointKind::Prismatic) => "prismática".to_string(),
            Msg::Numeric => "numérico".to_string(),
            Msg::Symbolic => "simbólico".to_string(),
            Msg::StepTitle { k, n } => format!(" Passo {k}/{n} "),
            Msg::NoSteps => "sem passos".to_string(),
            Msg::MoreBelow { lines, key } => format!(" ↓ mais {lines} ({key} ou roda) "),
            Msg::MoreAbove { key } => format!(" ↑ mais ({key}) "),
            Msg::Where => "onde ".to_string(),
            Msg::From => "de  ".to_string(),
            Msg::BaseStill => "a base não gira".to_string(),
            Msg::BaseNoAngular => "nem tem aceleração angular".to_string(),
            Msg::BaseGravity => "a base acelera para cima com g: a gravidade entra em cada elo por v̇ (g liga e desliga)".to_string(),
            Msg::Omega { i, k } => format!("velocidade angular do elo {i}, no sistema {{{k}}}"),
            Msg::OmegaDot { i, k } => format!("aceleração angular do elo {i}, no sistema {{{k}}}"),
            Msg::VDot { k } => format!("aceleração linear da origem do sistema {{{k}}}"),
            Msg::VcDot { i, k } => format!("aceleração linear do centro de massa do elo {i}, no sistema {{{k}}}"),
            Msg::Inertial { i, k } => format!("força resultante sobre o elo {i} (Newton), no sistema {{{k}}}"),
            Msg::EulerMoment { i, k } => {
                format!("momento resultante sobre o elo {i} em torno do seu centro de massa (Euler), no sistema {{{k}}}")
            }
            Msg::HandLoad { load: LoadKind::Force, k } => {
                format!("a força que a garra exerce no ambiente, no sistema {{{k}}}")
            }
            Msg::HandLoad { load: LoadKind::Moment, k } => {
                format!("o momento que a garra exerce no ambiente, em torno da origem de {{{k}}}, no sistema {{{k}}}")
            }
            Msg::HandLoadCraig { load, k } => format!(
                                "{} que a garra exerce no ambiente, em {{{k}}} (paralelo a {{{}}}, na ponta)",
                                load_pt(load),
                                k.saturating_sub(1)
                            ),
            Msg::BaseLoad { load, k } => format!("{} que a base exerce no elo 1 na junta 1, no sistema {{{k}}}", load_pt(load)),
            Msg::JointLoad { load, i, k } => format!("{} que o elo {} exerce no elo {i} na junta {i}, no sistema {{{k}}}", load_pt(load), i - 1),
            Msg::TauForce { i } => format!("força da junta {i}: a componente de f ao longo do eixo da junta"),
            Msg::TauTorque { i } => format!("torque da junta {i}: a componente de n ao longo do eixo da junta"),
            Msg::GravityOperand => "gravidade em {0} (g liga e desliga)".to_string(),
            Msg::TipFrame { tip, last } => format!("I (o sistema {{{tip}}} é {{{last}}} levado à ponta)"),
            Msg::QuizHidden => "= ?   (modo quiz: qual é o resultado? → mostra os números)".to_string(),
            Msg::GravityOn { g } => format!("gravidade ligada {g}"),
            Msg::GravityOff => "gravidade DESLIGADA (v̇₀ = 0)".to_string(),
            Msg::ViewMode => " · VISTA: ←→↑↓ gira, v termina".to_string(),
            Msg::StepOf { k, n } => format!("passo {k}/{n} "),
            Msg::Keys => "←/→ passo  PgUp/PgDn elo  e editar  m pose  r robô  s simbólico  g gravidade  a braço  c cores  Espaço tocar  ? ajuda  q sair".to_string(),
            Msg::ShortKeys => "←/→ passo  e editar  m pose  a braço  ? ajuda  q sair".to_string(),
            Msg::LessonKeys => "n/p passo da lição  J/K rola  ←/→ passo  L/Esc fecha  ? ajuda".to_string(),
            Msg::WideLessonKeys => "n/p (ou ]/[) passo da lição  J/K rola a lição  ←/→ passo  s simbólico  e editar  L/Esc fecha a lição  ? ajuda  q sair".to_string(),
            Msg::PoseKeys => "↑↓ escolhe  ←/→ move  Shift fino  Home/End limites  m/Esc fecha".to_string(),
            Msg::ArmKeys => "a/Esc volta  ←/→ passo  v gira  1 2 3 0 vistas  c cores  ? ajuda".to_string(),
            Msg::Changed { list } => format!("alterado: {list}"),
            Msg::OutsideLimits { joint, value, lo, hi } => format!("⚠ {joint} = {value} fora de qlim [{lo}, {hi}]"),
            Msg::Playing { seconds } => format!("▶ {seconds} s/passo"),
            Msg::QuizOn => "quiz".to_string(),
            Msg::SymbolicOn => "simbólico: os parâmetros e q, q̇, q̈ ficam símbolos, como no quadro — s: números".to_string(),
            // `derive` stays within its work budget up to about 7 links of ordinary data; past that only numbers.
            Msg::SymbolicRefused { max, robot, links, source } if links <= 7 => format!(
                                "o modo simbólico é para braços de até {max} elos ({robot} tem {links}); experimente `nelab derive {source} --form trace`"
                            ),
            Msg::SymbolicRefused { max, robot, links, source } => format!(
                                "o modo simbólico é para braços de até {max} elos ({robot} tem {links}); formas fechadas de {links} elos são grandes demais: `nelab trace {source}` dá cada passo em números"
                            ),
            Msg::LessonsDoNotLoad { why } => format!("as lições não carregam: {why}"),
            Msg::NoLessons => "nenhuma lição incluída ainda (elas vão em lessons/pt e lessons/en)".to_string(),
            Msg::LessonNoSteps => "esta lição não tem passos no stepper".to_string(),
            Msg::LessonNoStepsRead => "esta lição não tem passos no stepper: leia-a no painel".to_string(),
            Msg::LessonLast { count } => format!("esse foi o último passo da lição ({count}/{count}); L a fecha"),
            Msg::LessonFirst => "este é o primeiro passo da lição".to_string(),
            Msg::GravityToggled { on: true, tau } => format!("gravidade ligada → τ = {tau}"),
            Msg::GravityToggled { on: false, tau } => format!("gravidade desligada: v̇₀ = 0, como nas notas → τ = {tau}"),
            Msg::Loaded { robot } => format!("{robot} carregado"),
            Msg::LoadedNumeric { robot, why } => format!("{robot} carregado, em números: {why}"),
            Msg::StepOnRobot { name, robot } => format!("este passo é do {name}: {robot} carregado"),
            Msg::LessonRobot { robot, why } => format!("robô da lição `{robot}`: {why}"),
            Msg::LessonStepFailed { k, n, why } => format!("passo {k}/{n} da lição: {why}"),
            Msg::NoSuchStep { robot, phase, i, quantity } => format!("{robot} não tem o passo ({}, i = {i}, {quantity})", Msg::Phase(phase).pt()),
            Msg::RobotFailed { robot, why } => format!("robô `{robot}`: {why}"),
            Msg::NegativeMass { link, mass } => format!("elo {link}: a massa {mass} é negativa; uma massa deve ser ≥ 0"),
            Msg::BadInertia { link, why: _ } => format!(
                                "elo {link}: o tensor de inércia não é positivo semidefinido (xx, yy, zz ≥ 0, xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz, det ≥ 0)"
                            ),
            Msg::Applied { name, value, tau } => format!("{name} = {value} → τ = {tau}"),
            Msg::NotFinite { text, value } => format!("`{text}` dá {value}, não um número finito"),
            Msg::SyntaxAt { at } => format!("a expressão não é lida a partir do caractere {at}:"),
            Msg::Command { command } => format!("para reproduzir: {command}"),
            Msg::Theme { name } => format!("tema {name}"),
            Msg::PlayStarted { seconds } => format!("reprodução: um passo a cada {seconds} s (Espaço para, + − muda)"),
            Msg::PlayStopped => "reprodução parada".to_string(),
            Msg::PlaySpeed { seconds } => format!("um passo a cada {seconds} s"),
            Msg::QuizToggled { on: true } => "quiz: cada passo mostra a fórmula antes dos números (→ revela)".to_string(),
            Msg::QuizToggled { on: false } => "quiz desligado".to_string(),
            Msg::NothingToClose => "Esc: nada aberto para fechar — q sai".to_string(),
            Msg::JointOutside { joint, value, lo, hi } => format!("a junta {joint} está fora do seu qlim: q{joint} = {value}, o intervalo é [{lo}, {hi}]"),
            Msg::WrongLength { name, count, robot, n } => format!(
                                "{name} tem {}; {robot} tem {}",
                                crate::words::count(count, "valor", "valores"),
                                crate::words::count(n, "junta", "juntas")
                            ),
            Msg::NotAValue { name, k, value } => format!("{name}[{k}] = {value}: um número ou uma expressão como \"pi/4\""),
            Msg::NoTerminal { robot } => format!(
                                "o stepper precisa de um terminal (stdin e stdout não são ambos TTY)\n  dica: para os mesmos passos em texto, rode `nelab trace {robot}` (--format json para scripts)"
                            ),
            Msg::TerminalFailed { why } => format!("o terminal falhou: {why}"),
            Msg::HelpTitle => " Teclas — ? ou Esc fecha ".to_string(),
            Msg::HelpScrolls => " ↑↓ ou roda rola ".to_string(),
            Msg::HelpNote => "A tabela se preenche a cada passo; a célula atual fica destacada; τᵢ fica na coluna de ⁱ⁻¹nᵢ₋₁, de onde sai. Nas iterações reversas o braço mostra f e n (com uma seta curva em torno do eixo) na junta.".to_string(),
            Msg::HelpNumbers => "Números com ponto decimal (0.5), como na sintaxe das expressões; listas separadas por vírgulas.".to_string(),
            Msg::HelpKey(key) => help_text(key).to_string(),
            Msg::KeyCaps(HelpKey::Play) => "Espaço".to_string(),
            Msg::KeyCaps(key) => key.caps().to_string(),
            Msg::PickerTitle => " Robô — ↑↓ escolhe, Enter carrega, Esc fecha ".to_string(),
            Msg::DoesNotLoad { why } => format!("não carrega: {why}"),
            Msg::LessonsTitle => " Lições — ↑↓ escolhe, Enter abre, Esc fecha ".to_string(),
            Msg::Steps { n: 1 } => " · 1 passo".to_string(),
            Msg::Steps { n } => format!(" · {n} passos"),
            Msg::EditorHint => "Enter aplica · Tab ↑↓ move · Ctrl-U limpa".to_string(),
            Msg::EditorTitle => " Editar q, q̇, q̈, parâmetros · Esc fecha ".to_string(),
            Msg::Refused => "  recusado (Tab de novo descarta):".to_string(),
            Msg::PoseTitle => " Pose — controles deslizantes por junta ".to_string(),
            Msg::PoseHint => "↑↓ escolhe · ←/→ move · Shift+←/→ fino · Home/End limites".to_string(),
            Msg::PoseOutside => "fora de qlim".to_string(),
            Msg::TooSmall => "o nelab precisa de um terminal maior".to_string(),
            Msg::AtLeast { w, h, width, height } => format!("pelo menos {w}×{h}, este tem {width}×{height}"),
            Msg::ArmFrom { columns } => format!("(o braço aparece a partir de {columns} colunas; q sai)"),
            Msg::Quantities => " Grandezas ".to_string(),
            Msg::QuantitiesScrolled { a, b, last } => format!(" Grandezas · sistemas {{{a}}}…{{{b}}} de {{0}}…{{{last}}} (a roda rola) "),
            Msg::ArmTitle { view } => format!(" Braço · {view} "),
            Msg::ViewName { preset } => format!("vista {preset}"),
            Msg::ViewAngles { azimuth, elevation } => format!("az {azimuth}° el {elevation}°"),
            Msg::Axes => " eixos · ".to_string(),
            Msg::CurrentLink => "elo atual".to_string(),
            Msg::LongestArrow { f, n } => format!("maior seta: |f| {f}, |n| {n}"),
            Msg::LessonTitle { section, title } => format!(" Lição §{section} · {title} "),
            Msg::LessonStep => "Passo".to_string(),
            Msg::LessonMoved => "(o stepper saiu deste passo: n / p voltam aos passos da lição)".to_string(),
            Msg::LessonNoStepsPane => "(esta lição não tem passos no stepper)".to_string(),
            Msg::Exercises => "Exercícios".to_string(),
            Msg::StepsInStepper { robot } => format!("Passos no stepper (nelab {robot}, tecla L)"),
            Msg::LessonsList { lang } => format!("lições ({lang}); leia uma com `nelab lesson ID`:"),
            Msg::NoLesson { id } => format!("não há lição `{id}`"),
            Msg::Check => "conferir".to_string(),
            Msg::PlotTitle => "τ ao longo do movimento até q*".to_string(),
            Msg::PlotTime => "t (s)".to_string(),
            Msg::PlotJoint => "junta".to_string(),
            Msg::PlotKeys => "← → tempo · ↑ ↓ junta · e q* · t fecha".to_string(),
            Msg::PlotOpened => "gráfico: ← → percorrem a trajetória, a recursão acompanha; a meta q* se define no editor (e)".to_string(),
        }
    }
}

fn load_pt(load: LoadKind) -> &'static str {
    match load {
        LoadKind::Force => "a força",
        LoadKind::Moment => "o momento",
    }
}

/// Craig's steps (§6.5), in Portuguese (the English are his own names, `Law::craig_name`).
fn craig(law: Law) -> &'static str {
    match law {
        Law::OmegaRevolute => "ω para fora (rotacional)",
        Law::OmegaPrismatic => "ω para fora (prismática)",
        Law::OmegaDotRevolute => "ω̇ para fora (rotacional)",
        Law::OmegaDotPrismatic => "ω̇ para fora (prismática)",
        Law::VDotRevolute => "v̇ para fora (rotacional)",
        Law::VDotPrismatic => "v̇ para fora (prismática)",
        Law::VcDot => "v̇c para fora",
        Law::Force => "F = m v̇c para fora",
        Law::Moment => "N para fora (Euler)",
        Law::ForceBalance => "f para dentro",
        Law::MomentBalance => "n para dentro",
        Law::TauRevolute => "τ = nᵀẐ",
        Law::TauPrismatic => "τ = fᵀẐ",
    }
}

/// What a row of the key overlay does.
fn help_text(key: HelpKey) -> &'static str {
    match key {
        HelpKey::PreviousLink => "início desta iteração, depois a anterior",
        HelpKey::LessonClose => "numa lição: fecha-a (o stepper fica onde está)",
        HelpKey::Presets => "vê o plano XY, XZ, YZ de {0}; 0: a vista 3-D",
        HelpKey::Next => "próximo passo (no quiz: primeiro os números)",
        HelpKey::Previous => "passo anterior",
        HelpKey::NextLink => "próxima iteração (um elo inteiro)",
        HelpKey::Ends => "primeiro passo, último passo",
        HelpKey::Scroll => "rola o painel do passo (a roda do mouse rola o painel sob ela)",
        HelpKey::Edit => "edita q, q̇, q̈ e os parâmetros (Enter aplica, Esc fecha)",
        HelpKey::Pose => "pose com controles deslizantes: ↑↓ junta, ←/→ move dentro de qlim, Shift fino",
        HelpKey::Robot => "escolhe um robô (os incluídos e os arquivos da linha de comando)",
        HelpKey::Symbolic => "numérico ↔ simbólico: formas fechadas como no quadro (até 3 elos)",
        HelpKey::Lessons => "lições: Enter abre uma ao lado do passo; o stepper a acompanha",
        HelpKey::LessonSteps => "numa lição: próximo / anterior passo (robô, estado); J K a rolam",
        HelpKey::Gravity => "gravidade liga/desliga (desligada: v̇₀ = 0, como nas notas)",
        HelpKey::Turn => "gira a vista: ←→ azimute, ↑↓ elevação, v ou Esc ao terminar",
        HelpKey::ArmOnly => "só o braço, na tela inteira (para projetor); a ou Esc volta",
        HelpKey::Theme => "cores: escuro → claro → alto contraste",
        HelpKey::Play => "reprodução automática: um passo por intervalo",
        HelpKey::Speed => "reprodução mais rápida / mais lenta",
        HelpKey::Command => "o comando `nelab trace …` que reproduz este robô e estado (também impresso ao sair)",
        HelpKey::Quiz => "quiz: a fórmula de cada passo antes dos números, para perguntar à turma",
        HelpKey::Plot => "τ(t) até a meta q* (definida com e): ←→ tempo, ↑↓ junta",
        HelpKey::Help => "esta ajuda",
        HelpKey::Quit => "sair (Esc só fecha o que está aberto)",
    }
}
