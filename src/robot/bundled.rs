//! The robots that ship inside the binary (`robots/*.toml`, SPEC §5).

/// (id, file text), in the order `nelab robots` lists them.
pub const BUNDLED: &[(&str, &str)] = &[
    ("planar2r", include_str!("../../robots/planar2r.toml")),
    ("planar2r-mdh", include_str!("../../robots/planar2r-mdh.toml")),
    ("planar2r-rods", include_str!("../../robots/planar2r-rods.toml")),
    ("planar3r", include_str!("../../robots/planar3r.toml")),
    ("stanford", include_str!("../../robots/stanford.toml")),
    ("stanford-rrp", include_str!("../../robots/stanford-rrp.toml")),
    ("puma560", include_str!("../../robots/puma560.toml")),
    ("puma560-mdh", include_str!("../../robots/puma560-mdh.toml")),
    ("scara", include_str!("../../robots/scara.toml")),
    ("cylindrical", include_str!("../../robots/cylindrical.toml")),
    ("cartesian", include_str!("../../robots/cartesian.toml")),
];

/// The default arm of the stepper.
pub const DEFAULT: &str = "planar2r";
