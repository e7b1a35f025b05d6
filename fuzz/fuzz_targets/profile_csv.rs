//! The plate-profile CSV parser and the detent built from what it accepts: any text gives a
//! profile or an error naming the file and line; nothing panics.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shift_robot::physics::{Detent, DetentParams, Profile};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Profile::parse(text, "fuzz.csv") {
        Ok(profile) => {
            // the detent's tables are built from every accepted profile (or refused)
            let _ = Detent::new(&profile, DetentParams::default());
        }
        Err(e) => assert!(e.to_string().contains("fuzz.csv"), "{e}"),
    }
});
