//! The robot-file loader on arbitrary text: it answers a model or an error, never panics,
//! and an error's place lies within the file and quotes its line. A model that loads can
//! be used. Seed it with the robot files: `mkdir -p fuzz/corpus/robot_file && cp robots/*.toml
//! tests/fixtures/*/*.toml fuzz/corpus/robot_file/`.

#![no_main]

use libfuzzer_sys::fuzz_target;
use nelab::i18n::Lang;
use nelab::robot::load;

fuzz_target!(|data: &[u8]| {
    let Ok(source) = std::str::from_utf8(data) else { return };
    match load("fuzz", "fuzz.toml", source) {
        Ok(model) => {
            let _ = (model.numeric(), model.default_state(), model.warnings(), model.joints());
        }
        Err(error) => {
            let shown = error.to_string();
            assert!(shown.contains(error.message(Lang::En)));
            if let Some(place) = &error.place {
                let text = source.split('\n').nth(place.line - 1).expect("the error's line is in the file");
                assert_eq!(place.text, text.trim_end_matches('\r'));
                assert!((1..=text.chars().count() + 1).contains(&place.column), "{shown}");
            }
        }
    }
});
