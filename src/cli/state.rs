//! The state flags shared by `trace`, `derive`, `check` and the stepper:
//! `--q --qd --qdd --deg --set --gravity --tip-force --tip-moment`.

use super::CliError;
use crate::robot::RobotModel;
use crate::workbench::{Inputs, Workbench};

#[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
#[derive(clap::Args, Debug, Clone, Default, PartialEq)]
pub struct StateArgs {
    /// Joint positions q: n comma-separated numbers or expressions (`pi/4,-0.5`).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Joint velocities q̇.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub qd: Option<String>,
    /// Joint accelerations q̈.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub qdd: Option<String>,
    /// Read revolute-joint values of --q, --qd and --qdd in degrees.
    #[arg(long)]
    pub deg: bool,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Gravity acceleration in frame {0}: X,Y,Z (default: the robot file's).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub gravity: Option<String>,
    /// Force the last link exerts on the environment, in the last frame (the notes' ^n f_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_force: Option<String>,
    /// Moment the last link exerts on the environment, in the last frame (^n n_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_moment: Option<String>,
}

impl StateArgs {
    /// The flags as plain data for [`Workbench::new`].
    pub fn inputs(&self) -> Inputs {
        Inputs {
            q: self.q.clone(),
            qd: self.qd.clone(),
            qdd: self.qdd.clone(),
            deg: self.deg,
            set: self.set.clone(),
            gravity: self.gravity.clone(),
            tip_force: self.tip_force.clone(),
            tip_moment: self.tip_moment.clone(),
        }
    }

    /// Applies `--set` to the model, then builds the arm and the state.
    ///
    /// # Errors
    /// A malformed flag, an unknown parameter, a wrong count, a physically invalid override.
    pub fn workbench(&self, model: RobotModel) -> Result<Workbench, CliError> {
        Ok(Workbench::new(model, &self.inputs())?)
    }
}
