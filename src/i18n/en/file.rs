//! What a robot file has wrong, in English.

use crate::i18n::FileMsg;

impl crate::i18n::En for FileMsg<'_> {
    fn en(&self) -> String {
        match *self {
            FileMsg::Triangle { moments: [a, b, c] } => format!(
                "principal moments {a:.4}, {b:.4}, {c:.4} break the triangle inequality ({c:.4} > {a:.4} + {b:.4}): no rigid body has them"
            ),
            FileMsg::FarCentre { distance, apart, reach } => format!(
                "the centre of mass lies {distance:.3} from the link (its joints are {apart:.3} apart, the arm reaches {reach:.3}): check units and frames"
            ),
            FileMsg::NoGravity => "gravity is zero: v̇₀ = 0, exactly as the notes leave it out".to_string(),
            FileMsg::OnLink { link, message } => format!("link {link}: {message}"),
            FileMsg::CannotRead { name, why } => format!("cannot read {name}: {why}"),
            FileMsg::RowsNotRegular { name } => format!("{name} is not a regular file"),
            FileMsg::RowsNotRegularHint => "give a file of rows, or `-` to read standard input".to_string(),
            FileMsg::NotRegular { name } => format!("{name} is not a regular file (a folder, a device or a pipe): give a .toml file"),
            FileMsg::TooLarge { name, kib } => format!("{name} is larger than {kib} KiB: not a robot file or a sheet"),
            FileMsg::NotUtf8 { name, at } => format!("{name} is not UTF-8 text (byte {at} is not): not a robot file or a sheet"),
            FileMsg::GiveRobot => "give a bundled robot id (see `nelab robots`) or the path of a .toml file".to_string(),
            FileMsg::NoSuchRobot { name } => format!("no bundled robot `{name}` and no such file"),
            FileMsg::BundledRobots { near, list } => match near {
                Some(n) => format!("did you mean `{n}`? bundled robots: {list}"),
                None => format!("bundled robots: {list}"),
            },
            FileMsg::NotARobotName { name } => format!("`{name}` is neither a bundled robot nor a .toml file"),
            FileMsg::SheetRobot => "a sheet names a bundled robot (`robot = \"planar2r\"`, see `nelab robots`) or a .toml file beside it".to_string(),
            FileMsg::Syntax { toml } => format!("TOML syntax error: {toml}"),
            FileMsg::SyntaxHint { toml } if toml.starts_with("duplicate key") => "a key may appear once per table: keep one of them".to_string(),
            FileMsg::SyntaxHint { toml } if toml.starts_with("invalid basic string") => "close the text with `\"` on the same line".to_string(),
            FileMsg::SyntaxHint { .. } => "TOML is written `key = value`, one per line, with text in double quotes and tables headed [name] or [[links]]".to_string(),
            FileMsg::NotARobot { serde } => serde.to_string(),
            FileMsg::UnknownKey { key } => format!("unknown key `{key}`"),
            FileMsg::NearKey { near, list } => format!("did you mean `{near}`? (allowed here: {list})"),
            FileMsg::AllowedKeys { list } => format!("allowed here: {list}"),
            FileMsg::MissingKey => "missing key".to_string(),
            FileMsg::AddLinks => "add one [[links]] table per joint, each with joint, theta, d, a, alpha and mass".to_string(),
            FileMsg::AddTopKey { field, help } => format!("add `{field} = …` at the top of the file, above the first [table] header ({help})"),
            FileMsg::AddKey { field, table, help } => format!("add `{field} = …` to {table} that starts here ({help})"),
            FileMsg::Table { table } => match table.rsplit_once('.') {
                Some((_, inline)) => format!("the {inline} table"),
                None if table.starts_with("links") => "the [[links]] table".to_string(),
                None => format!("the [{table}] table"),
            },
            FileMsg::Misplaced { field, table } => format!(
                                "`{field}` is a top-level key, but TOML puts the keys below a header into {table}: move it above the first header"
                            ),
            FileMsg::WrongType { found } => format!("wrong type: found {found}"),
            FileMsg::Expected { what } => format!("expected {what}"),
            FileMsg::SeeSpec => "see SPEC §1".to_string(),
            FileMsg::FieldHelp { field } => field_help(field).to_string(),
            FileMsg::UnknownConvention { written } => format!("unknown convention \"{written}\""),
            FileMsg::NearConvention { near } => format!("did you mean \"{near}\"? (\"standard\": the notes' DH; \"modified\": Craig's)"),
            FileMsg::NoLinks => "a robot needs at least one link".to_string(),
            FileMsg::BadName { name } => format!("`{name}` is not a usable name"),
            FileMsg::NameRule => "start with a letter; use letters, digits and _".to_string(),
            FileMsg::BuiltinName { name } => format!("`{name}` is a built-in name"),
            FileMsg::OtherName => "choose another name, such as `pi2` or `my_pi`".to_string(),
            FileMsg::ParameterRule => "a parameter's value is a number or an expression over numbers and pi, not other parameters".to_string(),
            FileMsg::UnknownJoint { written } => format!("unknown joint type \"{written}\""),
            FileMsg::NearJoint { near } => format!("did you mean \"{near}\"? (\"revolute\" or \"prismatic\")"),
            FileMsg::EmptyRange { lo, hi } => format!("the range [{lo}, {hi}] is empty"),
            FileMsg::WriteRange => "write [lowest, highest]".to_string(),
            FileMsg::StateLength { name, values, joints } => format!(
                                "`{name}` has {}, but the robot has {}",
                                crate::words::count(values, "value", "values"),
                                crate::words::count(joints, "joint", "joints")
                            ),
            FileMsg::OnePerJoint { n } => format!("give one value per joint: {n} in all"),
            FileMsg::Components { found } => format!("expected 3 components, found {found}"),
            FileMsg::WriteXyz => "write [x, y, z]".to_string(),
            FileMsg::Values { n, found } => format!("expected {n} values, found {found}"),
            FileMsg::Infinite { written } => format!("{written} is not a finite number"),
            FileMsg::WriteFinite => "write a finite number".to_string(),
            FileMsg::NotFinite { written, value } => format!("`{written}` is not a finite number (it is {value})"),
            FileMsg::Uses { values } => format!("it uses {values} (from [parameters])"),
            FileMsg::CheckUndefined => "check for a division by zero, the root of a negative number or a huge power".to_string(),
            FileMsg::Unreadable { parser } => parser.to_string(),
            FileMsg::ValueSyntax { names } => {
                let names = names.unwrap_or("the file has none");
                format!(
                    "a value is a number or an expression over numbers, pi and the [parameters] names ({names}); joint variables such as q1 never appear in robot files"
                )
            },
            FileMsg::NegativeMass { mass } => format!("mass {mass} is negative; a mass must be ≥ 0"),
            FileMsg::InertiaNotFinite => "the inertia tensor has an entry that is not a finite number".to_string(),
            FileMsg::NotSemidefinite { moments } => format!(
                                "the inertia tensor is not positive semidefinite (principal moments {moments}): a tensor needs xx, yy, zz ≥ 0 and xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (and det ≥ 0)"
                            ),
            FileMsg::TensorRule => "a body's tensor has xx, yy, zz ≥ 0 and xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (and det ≥ 0); inertia is about the centre of mass".to_string(),
            FileMsg::ChangeThere { values } => format!("it uses {values} (from [parameters]): change it there"),
        }
    }
}

/// What goes in a robot file's `field`, in words (empty for a key with no help).
fn field_help(field: &str) -> &'static str {
    match field {
        "name" | "summary" => "text in double quotes, or one per language: { pt = \"…\", en = \"…\" }",
        "source" => "text in double quotes",
        "convention" => "\"standard\" (the notes' DH) or \"modified\" (Craig's)",
        "joint" => "\"revolute\" or \"prismatic\"",
        "theta" | "d" | "a" | "alpha" => {
            "a DH constant: a number or an expression in quotes, such as 0.5, \"l1\" or \"-pi/2\""
        }
        "mass" => "the link's mass: a number or an expression in quotes, such as 1.5 or \"m1\"",
        "xx" | "yy" | "zz" => "a moment of inertia: a number or an expression in quotes, such as 0.1 or \"I1\"",
        "xy" | "xz" | "yz" => "a product of inertia (default 0): a number or an expression in quotes",
        "gravity" => "[x, y, z]: the gravity acceleration in frame {0}, such as [0, 0, \"-g\"]",
        "com" => "[x, y, z]: the centre of mass in the link's frame {i}",
        "force" | "moment" | "position" => "[x, y, z], in frame {n}",
        "inertia" => "a table { xx = …, yy = …, zz = … } (xy, xz, yz default to 0)",
        "qlim" => "[lowest, highest]",
        "q" | "qd" | "qdd" => "one value per joint, such as [0, \"pi/4\"]",
        "links" => "one [[links]] table per joint (with double brackets)",
        "parameters" | "state" | "tip" => "a table",
        _ => "",
    }
}
