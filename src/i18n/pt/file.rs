//! What a robot file has wrong, in Portuguese.

use crate::i18n::FileMsg;

impl crate::i18n::Pt for FileMsg<'_> {
    fn pt(&self) -> String {
        match *self {
            FileMsg::Triangle { moments: [a, b, c] } => format!(
                "os momentos principais {a:.4}, {b:.4}, {c:.4} violam a desigualdade triangular ({c:.4} > {a:.4} + {b:.4}): nenhum corpo rígido os tem"
            ),
            FileMsg::FarCentre { distance, apart, reach } => format!(
                "o centro de massa fica a {distance:.3} do elo (as juntas estão a {apart:.3} uma da outra, o braço alcança {reach:.3}): confira unidades e sistemas de coordenadas"
            ),
            FileMsg::NoGravity => "a gravidade é nula: v̇₀ = 0, exatamente como as notas a deixam de fora".to_string(),
            FileMsg::OnLink { link, message } => format!("elo {link}: {message}"),
            FileMsg::CannotRead { name, why } => format!("não consigo ler {name}: {why}"),
            FileMsg::RowsNotRegular { name } => format!("{name} não é um arquivo comum"),
            FileMsg::RowsNotRegularHint => "dê um arquivo de linhas, ou `-` para ler a entrada padrão".to_string(),
            FileMsg::NotRegular { name } => format!("{name} não é um arquivo comum (é uma pasta, um dispositivo ou um pipe): dê um arquivo .toml"),
            FileMsg::TooLarge { name, kib } => format!("{name} tem mais de {kib} KiB: não é um arquivo de robô nem uma folha de respostas"),
            FileMsg::NotUtf8 { name, at } => format!(
                                "{name} não é texto UTF-8 (o byte {at} não é): não é um arquivo de robô nem uma folha de respostas"
                            ),
            FileMsg::GiveRobot => "dê o id de um robô incluído (veja `nelab robots`) ou o caminho de um arquivo .toml".to_string(),
            FileMsg::NoSuchRobot { name } => format!("não há robô incluído `{name}` nem arquivo com esse nome"),
            FileMsg::BundledRobots { near, list } => match near {
                Some(n) => format!("quis dizer `{n}`? robôs incluídos: {list}"),
                None => format!("robôs incluídos: {list}"),
            },
            FileMsg::NotARobotName { name } => format!("`{name}` não é um robô incluído nem um arquivo .toml"),
            FileMsg::SheetRobot => "uma folha nomeia um robô incluído (`robot = \"planar2r\"`, veja `nelab robots`) ou um arquivo .toml ao lado dela".to_string(),
            FileMsg::Syntax { toml } => {
                let what = if toml.starts_with("duplicate key") {
                    ": chave repetida"
                } else if toml.starts_with("invalid basic string") {
                    ": texto entre aspas sem fim"
                } else {
                    ""
                };
                format!("erro de sintaxe TOML{what}")
            },
            FileMsg::SyntaxHint { toml } if toml.starts_with("duplicate key") => "uma chave aparece uma vez por tabela: fique com uma delas".to_string(),
            FileMsg::SyntaxHint { toml } if toml.starts_with("invalid basic string") => "feche o texto com `\"` na mesma linha".to_string(),
            FileMsg::SyntaxHint { .. } => "TOML se escreve `chave = valor`, um por linha, com texto entre aspas duplas e tabelas com cabeçalho [nome] ou [[links]]".to_string(),
            FileMsg::NotARobot { serde: _ } => "valor que um arquivo de robô não aceita aqui (SPEC §1)".to_string(),
            FileMsg::UnknownKey { key } => format!("chave desconhecida `{key}`"),
            FileMsg::NearKey { near, list } => format!("quis dizer `{near}`? (aceitas aqui: {list})"),
            FileMsg::AllowedKeys { list } => format!("aceitas aqui: {list}"),
            FileMsg::MissingKey => "falta uma chave".to_string(),
            FileMsg::AddLinks => "acrescente uma tabela [[links]] por junta, cada uma com joint, theta, d, a, alpha e mass".to_string(),
            FileMsg::AddTopKey { field, help } => format!("acrescente `{field} = …` no início do arquivo, acima do primeiro cabeçalho [tabela] ({help})"),
            FileMsg::AddKey { field, table, help } => format!("acrescente `{field} = …` à {table} que começa aqui ({help})"),
            FileMsg::Table { table } => match table.rsplit_once('.') {
                Some((_, inline)) => format!("tabela {inline}"),
                None if table.starts_with("links") => "tabela [[links]]".to_string(),
                None => format!("tabela [{table}]"),
            },
            FileMsg::Misplaced { field, table } => format!(
                                "`{field}` é uma chave do início do arquivo, mas o TOML põe as chaves abaixo de um cabeçalho na {table}: mova-a para cima do primeiro cabeçalho"
                            ),
            FileMsg::WrongType { found } => format!("tipo errado: veio {}", found_pt(found)),
            FileMsg::Expected { what } => format!("esperado: {what}"),
            FileMsg::SeeSpec => "veja SPEC §1".to_string(),
            FileMsg::FieldHelp { field } => field_help(field).to_string(),
            FileMsg::UnknownConvention { written } => format!("convenção desconhecida \"{written}\""),
            FileMsg::NearConvention { near } => format!("quis dizer \"{near}\"? (\"standard\": a DH das notas; \"modified\": a de Craig)"),
            FileMsg::NoLinks => "um robô precisa de pelo menos um elo".to_string(),
            FileMsg::BadName { name } => format!("`{name}` não serve como nome"),
            FileMsg::NameRule => "comece com uma letra; use letras, algarismos e _".to_string(),
            FileMsg::BuiltinName { name } => format!("`{name}` é um nome reservado"),
            FileMsg::OtherName => "escolha outro nome, como `pi2` ou `my_pi`".to_string(),
            FileMsg::ParameterRule => "o valor de um parâmetro é um número ou uma expressão em números e pi, não em outros parâmetros".to_string(),
            FileMsg::UnknownJoint { written } => format!("tipo de junta desconhecido \"{written}\""),
            FileMsg::NearJoint { near } => format!("quis dizer \"{near}\"? (\"revolute\": rotacional; \"prismatic\": prismática)"),
            FileMsg::EmptyRange { lo, hi } => format!("o intervalo [{lo}, {hi}] é vazio"),
            FileMsg::WriteRange => "escreva [menor, maior]".to_string(),
            FileMsg::StateLength { name, values, joints } => format!(
                                "`{name}` tem {}, mas o robô tem {}",
                                crate::words::count(values, "valor", "valores"),
                                crate::words::count(joints, "junta", "juntas")
                            ),
            FileMsg::OnePerJoint { n } => format!("dê um valor por junta: {n} ao todo"),
            FileMsg::Components { found } => format!("esperadas 3 componentes, vieram {found}"),
            FileMsg::WriteXyz => "escreva [x, y, z]".to_string(),
            FileMsg::Values { n, found } => format!("esperados {n} valores, vieram {found}"),
            FileMsg::Infinite { written } => format!("{written} não é um número finito"),
            FileMsg::WriteFinite => "escreva um número finito".to_string(),
            FileMsg::NotFinite { written, value } => {
                let value = if value == "undefined" { "indefinido" } else { value };
                format!("`{written}` não é um número finito (vale {value})")
            },
            FileMsg::Uses { values } => format!("usa {values} (de [parameters])"),
            FileMsg::CheckUndefined => "procure uma divisão por zero, a raiz de um número negativo ou uma potência enorme".to_string(),
            FileMsg::Unreadable { parser: _ } => "esta expressão não se lê (o ^ mostra onde o leitor parou)".to_string(),
            FileMsg::ValueSyntax { names } => {
                let names = names.unwrap_or("o arquivo não tem nenhum");
                format!(
                    "um valor é um número ou uma expressão em números, pi e os nomes de [parameters] ({names}); variáveis de junta como q1 nunca aparecem em arquivos de robô"
                )
            },
            FileMsg::NegativeMass { mass } => format!("a massa {mass} é negativa; uma massa é ≥ 0"),
            FileMsg::InertiaNotFinite => "o tensor de inércia tem uma entrada que não é um número finito".to_string(),
            FileMsg::NotSemidefinite { moments } => format!(
                                "o tensor de inércia não é positivo semidefinido (momentos principais {moments}): um tensor precisa de xx, yy, zz ≥ 0 e xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (e det ≥ 0)"
                            ),
            FileMsg::TensorRule => "o tensor de um corpo tem xx, yy, zz ≥ 0 e xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (e det ≥ 0); a inércia é em torno do centro de massa".to_string(),
            FileMsg::ChangeThere { values } => format!("usa {values} (de [parameters]): corrija lá"),
        }
    }
}

/// serde's words for what it found (`a table`, `string "x"`, `integer `3``), in Portuguese.
fn found_pt(found: &str) -> String {
    const KINDS: [(&str, &str); 7] = [
        ("a table", "uma tabela"),
        ("an array", "uma lista"),
        ("string", "texto"),
        ("integer", "inteiro"),
        ("floating point", "número"),
        ("boolean", "booleano"),
        ("datetime", "data"),
    ];
    for (en, pt) in KINDS {
        if let Some(rest) = found.strip_prefix(en) {
            return format!("{pt}{rest}");
        }
    }
    found.to_string()
}

/// What goes in a robot file's `field`, in words (empty for a key with no help).
fn field_help(field: &str) -> &'static str {
    match field {
        "name" | "summary" => "texto entre aspas duplas, ou um por idioma: { pt = \"…\", en = \"…\" }",
        "source" => "texto entre aspas duplas",
        "convention" => "\"standard\" (a DH das notas) ou \"modified\" (a de Craig)",
        "joint" => "\"revolute\" (rotacional) ou \"prismatic\" (prismática)",
        "theta" | "d" | "a" | "alpha" => {
            "uma constante DH: um número ou uma expressão entre aspas, como 0.5, \"l1\" ou \"-pi/2\""
        }
        "mass" => "a massa do elo: um número ou uma expressão entre aspas, como 1.5 ou \"m1\"",
        "xx" | "yy" | "zz" => "um momento de inércia: um número ou uma expressão entre aspas, como 0.1 ou \"I1\"",
        "xy" | "xz" | "yz" => "um produto de inércia (0 se omitido): um número ou uma expressão entre aspas",
        "gravity" => "[x, y, z]: a aceleração da gravidade no sistema {0}, como [0, 0, \"-g\"]",
        "com" => "[x, y, z]: o centro de massa no sistema {i} do elo",
        "force" | "moment" | "position" => "[x, y, z], no sistema {n}",
        "inertia" => "uma tabela { xx = …, yy = …, zz = … } (xy, xz, yz são 0 se omitidos)",
        "qlim" => "[menor, maior]",
        "q" | "qd" | "qdd" => "um valor por junta, como [0, \"pi/4\"]",
        "links" => "uma tabela [[links]] por junta (com colchetes duplos)",
        "parameters" | "state" | "tip" => "uma tabela",
        _ => "",
    }
}
