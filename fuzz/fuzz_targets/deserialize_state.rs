//! The FMU-state deserializer against edited states: the input is a list of (offset, byte)
//! edits, XORed into a real serialized state mid-run, so that the fuzzer reaches past the header
//! into every field. An accepted state is restored and stepped; nothing may panic, and no
//! successful step may leave a non-finite output.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shift_robot::fmi2::xml::guid;
use shift_robot::fmu::instance::{FmuKind, Instance};
use shift_robot::fmu::machine::MachineState;
use shift_robot::model::ShiftRobot;
use shift_robot::physics::{default_resources_dir, DEG};
use std::sync::{Mutex, OnceLock};

struct Fixture {
    inst: Instance<ShiftRobot>,
    state: Vec<u8>,
}

fn fixture() -> &'static Mutex<Fixture> {
    static F: OnceLock<Mutex<Fixture>> = OnceLock::new();
    F.get_or_init(|| {
        let uri = format!("file://{}", default_resources_dir().display());
        let mut inst = shift_robot::fmi2::new_instance::<ShiftRobot>(
            "fuzz",
            FmuKind::CoSimulation,
            &guid::<ShiftRobot>(),
            Some(&uri),
            false,
        )
        .expect("instantiate");
        inst.set_real(&[14], &[76.3 * DEG]).expect("phi0");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("init");
        inst.exit_initialization_mode().expect("exit init");
        for k in 0..150 {
            inst.do_step(k as f64 * 1e-3, 1e-3).expect("step");
        }
        let state = inst.serialize(&inst.snapshot());
        Mutex::new(Fixture { inst, state })
    })
}

fuzz_target!(|data: &[u8]| {
    let mut f = fixture().lock().unwrap_or_else(|e| e.into_inner());
    let mut bytes = f.state.clone();
    for edit in data.chunks(3) {
        if let [hi, lo, x] = *edit {
            let at = (usize::from(hi) << 8 | usize::from(lo)) % bytes.len();
            bytes[at] ^= x;
        }
    }
    if data.len() % 3 == 1 {
        bytes.truncate(usize::from(data[0]) * bytes.len() / 256);
    }
    if let Ok(snap) = f.inst.deserialize(&bytes) {
        if f.inst.restore(&snap).is_ok() && f.inst.state == MachineState::StepMode {
            let t = f.inst.time();
            if f.inst.do_step(t, 1e-3).is_ok() {
                let mut out = [0.0; 4];
                f.inst
                    .get_real(&[200, 201, 212, 213], &mut out)
                    .expect("outputs");
                assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
            }
        }
    }
});
