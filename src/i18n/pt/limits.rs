//! As mensagens dos limites em português.

use crate::i18n::Pt;
use crate::i18n::limits::{LimitWhat, LimitsMsg};

impl Pt for LimitsMsg<'_> {
    fn pt(&self) -> String {
        match self {
            LimitsMsg::TooMany { flag, given, max, what } => {
                let what = match what {
                    LimitWhat::FigureSamples => "amostras que uma figura desenha",
                    LimitWhat::TrajectoryRows => "linhas que uma trajetória escreve",
                    LimitWhat::Threads => "threads (4 por núcleo)",
                };
                format!("{flag} {given} passa das {max} {what}")
            }
            LimitsMsg::TooManyHint { flag, max } => format!("use {flag} {max} ou menos"),
            LimitsMsg::NotRegularOutput { path } => {
                format!("{path} não é um arquivo comum: a figura só é escrita em um arquivo comum")
            }
            LimitsMsg::NotRegularOutputHint => "indique um arquivo novo ou existente, por exemplo -o tau.svg".into(),
            LimitsMsg::TooSlow { what, seconds } => format!(
                "a máquina estava lenta demais: {what} ainda estava sendo calculado após {seconds:.0} s, muito mais do que o seu limite de trabalho leva (a entrada não é grande demais)"
            ),
            LimitsMsg::TooSlowHint => "execute de novo quando a máquina estiver menos ocupada".into(),
            LimitsMsg::TooLarge { what, units } => format!(
                "{what} é grande demais para ser calculado simbolicamente: a álgebra precisou de mais de {units} passos"
            ),
            LimitsMsg::ReadAs { key, written, exact } => format!("aviso: {key} = {written} lido como {exact}"),
            LimitsMsg::KeepLiteral => "dica: --literal mantém cada número como foi escrito".into(),
            LimitsMsg::MoveLengths { from, to } => {
                format!("o início tem {from} valores de junta e o fim tem {to}")
            }
            LimitsMsg::MoveDuration { value } => {
                format!("--time: a duração é {value}; ela deve ser um número positivo de segundos")
            }
            LimitsMsg::MoveNotFinite => "todo valor de junta deve ser um número finito".into(),
            LimitsMsg::MoveOverflows => {
                "as posições, velocidades ou acelerações do movimento são grandes demais para um double (além de 1e308)"
                    .into()
            }
            LimitsMsg::MoveOverflowsHint => "use poses mais próximas ou um --time maior".into(),
            LimitsMsg::TauNotFinite { joint } => {
                format!("τ{joint} não é um número finito: os valores da linha transbordam")
            }
            LimitsMsg::TauNotFiniteHint => {
                "cada q, q̇ e q̈ deve ser pequeno o bastante para que τ fique abaixo de 1e308".into()
            }
            LimitsMsg::PagerFailed { pager } => {
                format!("o paginador `{pager}` falhou; a lição segue como texto")
            }
        }
    }
}
