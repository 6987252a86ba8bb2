//! The command line's words in Portuguese: `--help` keyed by command and argument id, the
//! parser's errors, nelab's own.

use crate::i18n::CliMsg;

impl crate::i18n::Pt for CliMsg<'_> {
    fn pt(&self) -> String {
        match *self {
            CliMsg::About { command, english } => about(command).unwrap_or(english).to_string(),
            CliMsg::Help { command, arg, english } => help(command, arg).unwrap_or(english).to_string(),
            CliMsg::ValueName(english) => value_name(english).unwrap_or(english).to_string(),
            CliMsg::UsageHeading => "Uso".to_string(),
            CliMsg::CommandsHeading => "Comandos".to_string(),
            CliMsg::ArgumentsHeading => "Argumentos".to_string(),
            CliMsg::OptionsHeading => "Opções".to_string(),
            CliMsg::OptionsWord => "[OPÇÕES]".to_string(),
            CliMsg::CommandWord => "<COMANDO>".to_string(),
            CliMsg::Values { list } => format!("[valores: {list}]"),
            CliMsg::Default { value } => format!("[padrão: {value}]"),
            CliMsg::HelpFlag => "mostra esta ajuda".to_string(),
            CliMsg::VersionFlag => "mostra a versão".to_string(),
            CliMsg::HelpCommand => "mostra esta ajuda ou a de um subcomando".to_string(),
            CliMsg::HelpCommandArg => "o subcomando cuja ajuda mostrar".to_string(),
            CliMsg::UnknownArgument { arg } => format!("argumento inesperado `{arg}`"),
            CliMsg::UnknownCommand { command } => format!("subcomando desconhecido `{command}`"),
            CliMsg::DidYouMean { suggestion } => format!("quis dizer `{suggestion}`?"),
            CliMsg::InvalidValue { value, arg } => format!("valor inválido `{value}` para `{arg}`"),
            CliMsg::PossibleValues { list } => format!("valores possíveis: {list}"),
            CliMsg::MissingValue { arg } => format!("`{arg}` precisa de um valor, e nenhum foi dado"),
            CliMsg::MissingRequired { args } => format!("faltam argumentos obrigatórios: {args}"),
            CliMsg::Conflict { arg, other } => format!("`{arg}` não pode ser usado com `{other}`"),
            CliMsg::TooMany { value } => format!("valor inesperado `{value}`: não cabem mais argumentos"),
            CliMsg::MissingCommand { commands } => format!("falta o subcomando: {commands}"),
            CliMsg::Unexpected => "a linha de comando não se lê".to_string(),
            CliMsg::SeeHelp { command } => format!("para mais, experimente `{command} --help`"),
            CliMsg::Hint => "dica".to_string(),
            CliMsg::Warning => "aviso".to_string(),
            CliMsg::NoCommand { word } => format!("não há subcomando, robô incluído nem arquivo `{word}`"),
            CliMsg::MistypedCommand { near, names } => {
                format!("quis dizer `nelab {near}`? (comandos: {names}; robôs: `nelab robots`)")
            }
            CliMsg::TooLarge { what, stop } => {
                format!("{what}: grande demais para calcular simbolicamente ({stop})")
            }
            CliMsg::CannotWrite { why } => format!("não consigo escrever a saída: {why}"),
        }
    }
}

/// A command's about, by its path (`""`: nelab itself).
pub(crate) fn about(command: &str) -> Option<&'static str> {
    Some(match command {
        "" => {
            "Newton–Euler lab: bancada de ensino e verificação da dinâmica inversa de braços robóticos pela formulação recursiva de Newton–Euler"
        }
        "robots" => "lista os robôs incluídos: id, nome, juntas, convenção, fonte",
        "show" => "mostra um robô: tabela DH, parâmetros de inércia, avisos",
        "trace" => "cada grandeza de cada iteração, em números",
        "derive" => "grandezas em forma fechada, simbolicamente: τ, M/V/G ou cada passo",
        "check" => {
            "a expressão do aluno é igual à deduzida? (saída 0 igual, 1 diferente, 2 entrada inválida, 3 indecidido)"
        }
        "sheet" => {
            "uma folha de respostas para preencher: cada chave que `check - --answers` aceita, na ordem da recursão"
        }
        "lesson" => "uma lição do curso, como texto (sem ID: a lista)",
        "exercise" => "um braço e um estado novos com o gabarito, para listas de exercícios que não se copiam",
        "trajectory" => "uma trajetória quíntica de repouso a repouso: linhas t, q, q̇, q̈ (CSV ou JSON lines)",
        "batch" => "τ para cada linha de um arquivo de trajetória (CSV ou JSON lines), em fluxo e em paralelo",
        "verify" => {
            "os resultados do programa do aluno contra os do nelab: a primeira grandeza diferente por estado, sua equação e o equívoco que ela revela (saída 0 tudo igual, 1 uma diferença)"
        }
        "plot" => "τᵢ(t) ao longo de um movimento quíntico, com as parcelas M q̈ / V / G, como figura SVG ou PNG",
        "completions" => {
            "um script de completação do shell: `nelab completions bash > ~/.local/share/bash-completion/completions/nelab`"
        }
        "man" => {
            "as páginas de manual (roff): `nelab man > nelab.1; man -l nelab.1`, `nelab man trace` ou todas com `--dir PASTA` (nelab.1, nelab-trace.1, …)"
        }
        _ => return None,
    })
}

/// An argument's help, by command and id; an id that means the same everywhere is written once.
pub(crate) fn help(command: &str, arg: &str) -> Option<&'static str> {
    Some(match (command, arg) {
        ("", "robots") => {
            "ids de robôs incluídos (veja `nelab robots`) ou caminhos de arquivos .toml: o stepper abre o primeiro; todos entram no seletor de robôs (`r`)"
        }
        ("", "theme") => {
            "as cores do stepper, para projetor (`c` alterna; NO_COLOR é respeitado): dark (texto claro em fundo escuro), light (texto escuro em fundo claro, para sala iluminada), high-contrast (preto e branco, negrito)"
        }
        ("", "play_seconds") => "segundos por passo na reprodução automática do stepper (Espaço), de 0.25 a 10",
        (_, "lang") => "o idioma de tudo o que se lê, pt ou en (padrão: LC_ALL, LC_MESSAGES, LANG, senão en)",
        ("check", "robot") => {
            "o id de um robô incluído ou o caminho de um arquivo .toml (uma folha pode nomeá-lo: dê `-`)"
        }
        (_, "robot") => "o id de um robô incluído ou o caminho de um arquivo .toml",
        (_, "q") => "posições das juntas q: n números ou expressões separados por vírgulas (`pi/4,-0.5`)",
        (_, "qd") => "velocidades das juntas q̇",
        (_, "qdd") => "acelerações das juntas q̈",
        ("trajectory" | "plot", "deg") => "lê em graus os valores de juntas rotacionais de --from e --to",
        (_, "deg") => "lê em graus os valores de juntas rotacionais de --q, --qd e --qdd",
        (_, "set") => "troca o valor de um parâmetro: NOME=VALOR (repetível)",
        (_, "gravity") => "aceleração da gravidade no sistema {0}: X,Y,Z (padrão: a do arquivo do robô)",
        (_, "tip_force") => "força que o último elo exerce no ambiente, no último sistema (o ⁿfₙ das notas): X,Y,Z",
        (_, "tip_moment") => "momento que o último elo exerce no ambiente, no último sistema (ⁿnₙ): X,Y,Z",
        ("trace", "format") => {
            "formato da saída: table (texto alinhado, até 100 colunas), json (SPEC §2), markdown ou latex (solução resolvida)"
        }
        ("derive", "form") => {
            "o que deduzir: tau (os torques τ das juntas), mvg (τ = M(q) q̈ + V(q, q̇) + G(q)), trace (cada grandeza de cada passo da recursão)"
        }
        ("derive", "method") => {
            "como deduzir (as formas fechadas coincidem exatamente): newton-euler (a recursão das notas; a de Craig para DH modificada) ou lagrange (equações de Euler–Lagrange a partir das energias, de forma independente)"
        }
        ("derive", "format") => "formato da saída",
        ("derive" | "check", "numeric") => "substitui os valores dos parâmetros (depois de --set)",
        ("derive", "christoffel") => {
            "com --form mvg: também V na forma de Christoffel (a convenção dos índices vem junto)"
        }
        ("derive", "coriolis") => {
            "com --form mvg: também a matriz de Coriolis C(q, q̇), V = C q̇, com a verificação exata de que Ṁ − 2C é antissimétrica"
        }
        ("derive", "digits") => {
            "algarismos significativos dos números em Unicode e LaTeX (padrão 4; o cabeçalho diz quando há arredondamento). Plain e JSON ficam exatos"
        }
        ("derive", "exact") => {
            "racionais exatos em todos os formatos (12428185949/8000000000) e, com --numeric, as funções de constantes mantidas (cos(3/10))"
        }
        ("check", "expr") => "a expressão do aluno, por exemplo '[0, 0, qdd1+qdd2]' ou 'm2 l1 l2 c2 qdd1 + …'",
        ("check", "tau") => "confere τ_N (uma força, se a junta for prismática)",
        ("check", "quantity") => {
            "confere uma grandeza intermediária: w2, wd2, vd1, vcd1, F2, N2, f1, n0 (o número é o sistema)"
        }
        ("check", "answers") => {
            "confere uma folha de respostas (TOML: `[answers]` nome = \"expressão\"); aponta o primeiro passo errado"
        }
        ("check", "assume") => "relações postas nos dois lados antes de comparar, por exemplo lc2=l2/2,I2=m2*l2^2/12",
        ("check", "hide_answer") => "diz o que está errado (que parte, que termo) sem mostrar a resposta certa",
        ("check", "format") => "text (padrão) ou json: o veredito estruturado, para correção automática",
        ("lesson", "id") => "o id da lição (veja `nelab lesson`)",
        ("exercise", "seed") => "o número do exercício: a mesma semente dá o mesmo exercício (padrão: do relógio)",
        ("exercise", "joints") => "as juntas, da base à garra: R (rotacional) e P (prismática), de 1 a 6",
        ("exercise", "convention") => "sistemas de coordenadas: standard (as notas) ou modified (Craig)",
        ("exercise", "format") => {
            "o arquivo do robô (toml), ou uma lista de exercícios para imprimir (latex) ou ler (markdown)"
        }
        ("check", "first") => "com --answers: explica só o primeiro passo errado (a raiz dos seguintes)",
        ("verify", "digits") => "algarismos significativos dos valores mostrados",
        ("derive", "literal") => {
            "mantém cada número do arquivo do robô como escrito: sem isto, um float que é o double mais próximo de kπ/m ou de um decimal curto (1.5707963267948966, 0.43180000000000002) é lido como esse valor exato (π/2, 0.4318), com um aviso"
        }
        ("exercise", "no_key") => "sem o gabarito (a folha para os alunos)",
        (_, "from") => "pose inicial q(0): n números ou expressões separados por vírgulas (`0,pi/4`)",
        (_, "to") => "pose final q(T)",
        (_, "time") => "duração T em segundos (um número ou uma expressão)",
        (_, "steps") => "número de amostras de t = 0 a t = T, incluindo as duas pontas (pelo menos 2)",
        ("trajectory", "format") => {
            "formato da saída: csv (uma linha por instante) ou json (JSON lines, um objeto por instante)"
        }
        ("batch", "file") => "as linhas (a saída de `nelab trajectory`); `-` ou nada lê a entrada padrão",
        ("batch", "input_format") => {
            "formato da entrada (padrão: detectado; JSON lines quando a primeira linha começa com `{`)"
        }
        ("batch", "format") => "formato da saída (padrão: o da entrada)",
        ("batch", "split") => "também as parcelas de τ = M q̈ + V + G: colunas Mqdd1…, V1…, G1…",
        ("batch", "all") => {
            "também cada grandeza da recursão de cada elo (os campos de `trace --format json`; em CSV `w2_x`, …)"
        }
        ("batch", "jobs") => "threads (padrão: todos os núcleos; 1 para um só)",
        ("verify", "file") => {
            "o que o programa do aluno escreveu: CSV (q1…, qd1…, qdd1…, depois tau1…, w2_x, …) ou JSON (os campos de `trace --format json`, um documento por estado); `-` lê a entrada padrão"
        }
        ("verify", "tol") => "tolerância relativa",
        ("plot", "output") => "a figura: um arquivo .svg ou .png",
        ("completions", "shell") => "o shell",
        ("man", "command") => "a página de um subcomando (`trace` dá nelab-trace(1)); nenhum: nelab(1)",
        ("man", "dir") => "escreve todas as páginas nesta pasta",
        _ => return None,
    })
}

/// A placeholder of the usage line, by its English.
fn value_name(english: &str) -> Option<&'static str> {
    Some(match english {
        "ROBOT" => "ROBÔ",
        "LIST" => "LISTA",
        "FILE" => "ARQUIVO",
        "NAME=VALUE" => "NOME=VALOR",
        "NAME=EXPR,…" => "NOME=EXPR,…",
        "NAME" => "NOME",
        "SECONDS" => "SEGUNDOS",
        "FORMAT" => "FORMATO",
        "INPUT_FORMAT" => "FORMATO",
        "THEME" => "TEMA",
        "LANG" => "IDIOMA",
        "DIR" => "PASTA",
        "COMMAND" => "COMANDO",
        "FORM" => "FORMA",
        "METHOD" => "MÉTODO",
        "SEED" => "SEMENTE",
        "JOINTS" => "JUNTAS",
        "CONVENTION" => "CONVENÇÃO",
        "JOBS" => "THREADS",
        "TOL" => "TOL",
        "SHELL" => "SHELL",
        "EXPR" => "EXPR",
        "ID" => "ID",
        "N" => "N",
        "T" => "T",
        "X,Y,Z" => "X,Y,Z",
        _ => return None,
    })
}
