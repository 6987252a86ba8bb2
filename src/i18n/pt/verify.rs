//! `verify` em português.

use crate::i18n::verify::VerifyMsg;

impl crate::i18n::Pt for VerifyMsg<'_> {
    fn pt(&self) -> String {
        match self {
            VerifyMsg::State { k, line, q, qd, qdd } => format!("estado {k} (linha {line}): q = {q}, q̇ = {qd}, q̈ = {qdd}"),
            VerifyMsg::Matches { compared } => format!("ok: as {compared} grandezas dadas conferem"),
            VerifyMsg::Differs { notation, name, equation, matched: 0 } => {
                format!("difere em {notation} ({name}, equação {equation})")
            }
            VerifyMsg::Differs { notation, name, equation, matched } => {
                format!("difere em {notation} ({name}, equação {equation}), depois de {matched} que conferem")
            }
            VerifyMsg::With { operands } => format!("com os valores do nelab: {operands}"),
            VerifyMsg::Expected { value } => format!("esperado   {value}"),
            VerifyMsg::Given { value } => format!("dado       {value}"),
            VerifyMsg::Difference { value } => format!("diferença  {value} (dado − esperado)"),
            VerifyMsg::Slip { mistake } => format!(
                "isto é o que a recursão dá com {}",
                crate::i18n::Pt::pt(&crate::i18n::check::CheckMsg::Mistake(*mistake))
            ) + &mistake.erratum().map(|e| format!(" (`nelab lesson errata`, §{e})")).unwrap_or_default(),
            VerifyMsg::Frame { notation, other, frame } => {
                let sup = crate::scripts::raised(&frame.to_string());
                let sub = crate::scripts::lowered(&other.to_string());
                format!("isto é {notation} escrito no sistema {{{other}}}: multiplique por {sup}R{sub}")
            }
            VerifyMsg::Same { states } => format!("o mesmo nos estados {states}"),
            VerifyMsg::Summary { matching, states, tol } => {
                format!("{matching} de {states} estados conferem (tolerância relativa {tol})")
            }
            VerifyMsg::Empty => "o arquivo está vazio: não há nada a verificar".into(),
            VerifyMsg::NothingToCompare => "este estado não dá grandeza alguma a comparar (só q, q̇, q̈)".into(),
            VerifyMsg::UnknownColumn { name } => format!("coluna desconhecida `{name}`"),
            VerifyMsg::UnknownColumnHint { state } => format!(
                "as colunas são o estado ({state}) e grandezas com os nomes das notas: tau1 (ou tau_1), w2_x = ²ω₂ x, wd1_z, vcd2_y, F1_x, f0_x = ⁰f₀ x, n0_z, R1_23, p2_x"
            ),
            VerifyMsg::LinkIndexed { name, instead } => {
                format!("a coluna `{name}` está nomeada pelo elo, não pelo sistema de coordenadas: use `{instead}`")
            }
            VerifyMsg::LinkIndexedHint => "nos nomes das notas, a força e o momento na junta i são ⁱ⁻¹fᵢ₋₁, ⁱ⁻¹nᵢ₋₁: os do elo 2 são f1_x…, n1_x… (DH padrão)".into(),
            VerifyMsg::Twice { name } => format!("a coluna `{name}` aparece duas vezes"),
            VerifyMsg::MissingState { name } => format!("o cabeçalho não tem a coluna `{name}`"),
            VerifyMsg::FieldCount { fields, header } => format!("{fields} campos, mas o cabeçalho nomeia {header}"),
            VerifyMsg::Separators => "as colunas são separadas por vírgulas, pontos e vírgulas, tabulações ou espaços, iguais em todas as linhas".into(),
            VerifyMsg::NotANumber { name, text } => format!("`{name}` é `{text}`, não um número finito"),
            VerifyMsg::NotANumberHint => "escreva números como 0.5, -1e-3 (NaN e infinitos são recusados)".into(),
            VerifyMsg::Tol { tol } => format!("--tol {tol} deve ser um número positivo"),
            VerifyMsg::TolHint => "por exemplo --tol 1e-6".into(),
            VerifyMsg::Digits => "--digits vai de 1 a 17".into(),
            VerifyMsg::CannotRead { file, error } => format!("não foi possível ler {file}: {error}"),
            VerifyMsg::TooLarge { file, mib } => format!("{file} tem mais de {mib} MiB"),
        }
    }
}
