//! `check` em português.

use crate::dynamics::Mistake;
use crate::i18n::check::{CheckMsg, How, Part};

fn part(p: Part) -> &'static str {
    match p {
        Part::Inertia => "M(q) q̈ (os termos de inércia)",
        Part::Velocity => "V(q, q̇) (os termos de Coriolis e centrífugos)",
        Part::Gravity => "G(q) (os termos de gravidade)",
    }
}

fn mistake(m: Mistake) -> &'static str {
    match m {
        Mistake::None => "a recursão correta",
        Mistake::BaseAxis => "todas as juntas girando em torno do eixo da base ⁰Ẑ₀ em vez de ⁱ⁻¹Ẑᵢ₋₁",
        Mistake::MixedFrames => {
            "o braço de alavanca ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ (em {i}) multiplicado vetorialmente por ⁱ⁻¹ω̇ᵢ, ⁱ⁻¹ωᵢ (em {i−1}), como na linha antes de (13)"
        }
        Mistake::OmegaZeroInEuler => "⁰ωᵢ em vez de ⁱωᵢ na equação de Euler (19)",
        Mistake::TipSign => {
            "a carga na garra com o sinal trocado (a força sobre a garra em vez da força que ela exerce)"
        }
        Mistake::NoPrismaticCoriolis => "o termo de Coriolis 2 ω × ḋ Ẑ da junta prismática omitido em v̇",
        Mistake::GravitySign => "a gravidade com o sinal trocado (v̇₀ = +g em vez de −g)",
        Mistake::NoGravity => "a gravidade esquecida (v̇₀ = 0 em vez de −g)",
        Mistake::ComFrame => {
            "o centro de massa medido a partir da outra ponta do elo (da junta em vez da origem de {i})"
        }
        Mistake::InertiaAboutJoint => "a inércia em relação à junta em vez de em relação ao centro de massa",
        Mistake::NoOmegaCrossAxis => "a equação (12) sem o termo ⁱ⁻¹ωᵢ₋₁ × θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁",
    }
}

fn shape(n: usize) -> String {
    match n {
        1 => "um valor".to_string(),
        3 => "um vetor de 3 componentes [x, y, z]".to_string(),
        n => format!("uma lista de {}", crate::words::count(n, "valor", "valores")),
    }
}

impl crate::i18n::Pt for CheckMsg<'_> {
    #[expect(clippy::too_many_lines, reason = "one exhaustive match: every message of the area")]
    fn pt(&self) -> String {
        match self {
            CheckMsg::EqualExactly { name } => format!("igual: o seu {name} é o deduzido (exatamente)"),
            CheckMsg::Equal { name, how, agreeing, states } => {
                let how = match how {
                    How::Exactly => "exatamente",
                    How::Numerically => "numericamente",
                    How::AtRobotValues => "nos valores dos parâmetros deste robô",
                };
                format!("igual: o seu {name} é o deduzido ({how}; confirmado em {agreeing} de {states} estados aleatórios)")
            }
            CheckMsg::UndecidedNoState { name } => format!(
                "indeciso: não foi possível decidir exatamente se o seu {name} é o deduzido, e nenhum dos lados pôde ser avaliado em estado aleatório algum"
            ),
            CheckMsg::Undecided { name, states } => format!(
                "indeciso: não foi possível decidir exatamente se o seu {name} é o deduzido; os dois coincidem em todos os {states} estados aleatórios testados"
            ),
            CheckMsg::DifferentForValues { name, values } => format!(
                "diferente como fórmula: o seu {name} coincide com o deduzido para os números deste robô ({values}), não para outros valores deles"
            ),
            CheckMsg::DifferentForValuesHint => "há um número onde a forma deduzida tem um parâmetro (ou supõe-se uma relação entre parâmetros); escreva o parâmetro, use --assume NOME=EXPR, ou --numeric para comparar números".into(),
            CheckMsg::BeyondDouble { name, states } => format!(
                "diferente além da precisão dupla: o seu {name} e o deduzido têm o mesmo valor com 14 algarismos significativos em todos os {states} estados testados, mas diferem exatamente"
            ),
            CheckMsg::BeyondDoubleHint => "um número da sua resposta difere do robô nos últimos algarismos: copie os números do arquivo do robô algarismo por algarismo, ou use --numeric para comparar valores".into(),
            CheckMsg::Different { name } => format!("diferente: o seu {name} não é o deduzido"),
            CheckMsg::At { q, qd, qdd, parameters } => {
                let with = if parameters.is_empty() { "sem parâmetros" } else { parameters };
                format!("em q = {q}, q̇ = {qd}, q̈ = {qdd}, com {with}:")
            }
            CheckMsg::Right { value } => format!("correto: {value}"),
            CheckMsg::Yours { value } => format!("o seu:   {value}"),
            CheckMsg::ComponentOf { name, axis } => format!("{name}, componente {axis}"),
            CheckMsg::RightMinusYours { difference } => format!("correto − o seu = {difference}"),
            CheckMsg::Missing { which, term } => format!("falta ao seu {which} o termo {term}"),
            CheckMsg::MissingIn { which, rates } => format!("falta ao seu {which} um termo em {rates}"),
            CheckMsg::Extra { which, term } => format!("o seu {which} tem o termo a mais {term}"),
            CheckMsg::WrongTerm { which, yours, right } => format!("o seu {which} tem {yours} onde o correto é {right}"),
            CheckMsg::NotRight { which, yours } => format!("o seu {which} tem {yours}, que não está correto"),
            CheckMsg::WrongIn { which, rates } => format!("o seu {which} tem um termo errado em {rates}"),
            CheckMsg::NoRate => "nenhuma velocidade de junta (um termo de gravidade ou constante)".into(),
            CheckMsg::More { count } => format!("… e mais {}", crate::words::count(*count, "termo", "termos")),
            CheckMsg::Part(p) => part(*p).into(),
            CheckMsg::MistakeIn { parts } => {
                let parts: Vec<&str> = parts.iter().map(|p| part(*p)).collect();
                format!("o erro está em {}", parts.join(" e em "))
            }
            CheckMsg::Frame { name, other, frame } => {
                let sup = crate::scripts::raised(&frame.to_string());
                let sub = crate::scripts::lowered(&other.to_string());
                format!("isto é {name} escrito no sistema {{{other}}}: multiplique por {sup}R{sub} para escrevê-lo em {{{frame}}}")
            }
            CheckMsg::Slip { name, mistake: m } => {
                let see = m.erratum().map_or_else(String::new, |k| format!(" — veja a errata {k} (`nelab lesson errata`)"));
                format!("isto é {name} com {}{see}", mistake(*m))
            }
            CheckMsg::Mistake(m) => mistake(*m).into(),
            CheckMsg::YourAnswer { error } => format!("a sua resposta: {error}"),
            CheckMsg::Shape { target, right, yours } => {
                format!("{target} é {}, mas a resposta é {}", shape(*right), shape(*yours))
            }
            CheckMsg::RunTogether { piece } => format!("`{piece}` foi lido como um só produto: falta uma vírgula?"),
            CheckMsg::DerivedUndefined { target, robot } => format!(
                "o {target} deduzido de `{robot}` é indefinido (uma divisão por zero ou a raiz de um número negativo nos seus valores); compare números com `nelab trace`"
            ),
            CheckMsg::YoursUndefined { target } => {
                format!("o seu {target} é indefinido (uma divisão por zero, ou um número grande demais para calcular)")
            }
            CheckMsg::YoursUndefinedAtValues { target } => format!(
                "o seu {target} é indefinido nos valores dos parâmetros deste robô (a raiz de um número negativo, ou uma divisão por zero), em todos os estados testados"
            ),
            CheckMsg::NoLinkNumber { name, stem } => format!("`{name}` precisa do número do elo, por exemplo `{stem}1`"),
            CheckMsg::UnknownQuantity { name } => format!(
                "grandeza desconhecida `{name}`: use tau1, w1 (ω), wd1 (ω̇), vd1 (v̇), vcd1 (v̇c), F1, N1, f0, n0 — o número é o sistema de coordenadas, como em ¹ω₁ e ⁰f₀"
            ),
            CheckMsg::NoTau { robot, n } => format!("`{robot}` tem {n} juntas: τ1 … τ{n}"),
            CheckMsg::NoSuchQuantity { robot, n, target, has } => {
                format!("`{robot}` tem {n} elos, e o seu traço não tem {target}; ele tem {has}")
            }
            CheckMsg::AssumeForm { relation } => format!("--assume `{relation}`: esperava NOME=EXPR, por exemplo lc2=l2/2"),
            CheckMsg::AssumeUnknown { name, robot, names } => {
                format!("--assume `{name}`: não é parâmetro de `{robot}` ({names})")
            }
            CheckMsg::AssumeSyntax { name, error } => format!("--assume {name}: {error}"),
            CheckMsg::AssumeSelf { name } => format!("--assume {name}: a relação usa o próprio {name}"),
            CheckMsg::AssumeHint => "por exemplo --assume lc2=l2/2,I2=m2*l2^2/12".into(),
            CheckMsg::SyntaxNames => "nomes: q1 qd1 qdd1 (θ1 θ̇1 θ̈1, d3 para uma junta prismática), c1 s12 …, os parâmetros do robô (`nelab show ROBÔ`)".into(),
            CheckMsg::TooLarge { stop } => {
                format!("comparar a resposta com a deduzida é grande demais para fazer simbolicamente: {stop}")
            }
            CheckMsg::TooLargeHint => {
                "a diferença tem termos demais para analisar: escreva a resposta como uma soma de termos menos numerosos e mais simples".into()
            }
            CheckMsg::SayWhat => "diga o que verificar: --tau N, --quantity NOME ou --answers ARQUIVO".into(),
            CheckMsg::SayWhatHint => "nelab check planar2r --tau 2 'm2 l1 l2 c2 qdd1 + …'".into(),
            CheckMsg::GiveExpression { name } => format!("dê a expressão a verificar para {name}"),
            CheckMsg::GiveExpressionHint => "coloque-a entre aspas depois da opção".into(),
            CheckMsg::Tol => "por exemplo --tol 1e-6".into(),
            CheckMsg::GiveSheet => "dê a folha: um arquivo .toml com [answers]".into(),
            CheckMsg::SheetNoRobot => "a folha não diz o robô".into(),
            CheckMsg::SheetNoRobotHint => "acrescente robot = \"planar2r\" à folha, ou dê o robô".into(),
            CheckMsg::SheetRobotMismatch { named, given } => {
                format!("a folha é para `{named}`, mas a linha de comando diz `{given}`")
            }
            CheckMsg::SheetRobotMismatchHint => "dê `-` para usar o robô da folha, ou corrija o robot = … da folha".into(),
            CheckMsg::SheetRobotPlace { name } => {
                format!("o robô `{name}` da folha não é um robô embutido nem um arquivo .toml ao lado da folha")
            }
            CheckMsg::SheetRobotPlaceHint => "uma folha nomeia um robô embutido (`nelab robots`) ou um arquivo da sua própria pasta, robot = \"braco.toml\"; dê qualquer outro robô na linha de comando".into(),
            CheckMsg::EntryError { key, error } => format!("answers.{key}: {error}"),
            CheckMsg::EntryTooLarge { stop } => {
                format!("grande demais para comparar com a deduzida ({stop}): escreva-a como uma soma de termos menos numerosos e mais simples")
            }
            CheckMsg::AllRight { graded } => format!("as {graded} respostas estão corretas"),
            CheckMsg::NoneWrong { graded } => format!("nenhuma resposta errada entre as {graded} corrigidas"),
            CheckMsg::WrongStep { step, root: true } => {
                format!("primeiro passo errado: {step} (a raiz: os passos seguintes dependem dele)")
            }
            CheckMsg::WrongStep { step, root: false } => format!("passo errado: {step}"),
            CheckMsg::ComesFrom { formula } => format!("ele vem de {formula}"),
            CheckMsg::ShouldBe { target, right } => format!("o correto é {target} = {right}"),
            CheckMsg::MoreWrong { count } => {
                format!("mais {} (sem --first, cada uma é explicada)", crate::words::count(*count, "resposta errada", "respostas erradas"))
            }
            CheckMsg::NothingGraded => "nenhuma resposta da folha pôde ser corrigida (marcadas com ! acima)".into(),
            CheckMsg::NothingGradedHint => "corrija essas respostas: as chaves são w1, wd1, vd1, vcd1, F1, N1, f0, n0, tau1, …".into(),
        }
    }
}
