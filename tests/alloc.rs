//! fmi2DoStep allocates nothing: a counting global allocator around every step of the ND
//! process (reversals, sticking, the gear-skip) and of ND with the limit block (impacts and
//! resting contact), with logging off, for the robot and for the rig controller.

use shift_robot::fmi2::xml::guid;
use shift_robot::fmu::instance::{FmuKind, Instance};
use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::model::ShiftRobot;
use shift_robot::physics::{default_resources_dir, DEG};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Allocations made by this thread (tests run in parallel threads).
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

fn count() {
    // try_with: the slot may be gone while the thread exits
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards to the system allocator and only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract for GlobalAlloc::alloc, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: ptr came from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: as for alloc.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn instance<M: FmuModel>() -> Instance<M> {
    let uri = format!("file://{}", default_resources_dir().display());
    shift_robot::fmi2::new_instance(
        "alloc",
        FmuKind::CoSimulation,
        &guid::<M>(),
        Some(&uri),
        false,
    )
    .unwrap()
}

/// Allocations in each of `steps` steps of 1 ms.
fn count_steps<M: FmuModel>(inst: &mut Instance<M>, steps: usize) -> Vec<usize> {
    (0..steps)
        .map(|k| {
            let before = allocations();
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            allocations() - before
        })
        .collect()
}

#[test]
fn do_step_allocates_nothing_in_steady_and_event_steps() {
    for limit in [None, Some(190.08 * DEG)] {
        let mut inst = instance::<ShiftRobot>();
        inst.set_real(&[14], &[76.3 * DEG]).unwrap();
        if let Some(j) = limit {
            inst.set_boolean(&[31], &[true]).unwrap();
            inst.set_real(&[22], &[j]).unwrap();
        }
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let counts = count_steps(&mut inst, 1000);
        let hits = inst.outputs().limit_hits;
        assert!(
            inst.outputs().settled,
            "{limit:?}: the run reached its events"
        );
        assert!(limit.is_none() || hits > 0);
        let allocating: Vec<(usize, usize)> = counts
            .iter()
            .enumerate()
            .filter(|(_, n)| **n > 0)
            .map(|(k, n)| (k, *n))
            .collect();
        assert!(
            allocating.is_empty(),
            "{limit:?}: steps that allocated: {allocating:?}"
        );
    }
}

#[test]
fn the_rig_controller_allocates_nothing_per_step() {
    let mut inst = instance::<RigControllerFmu>();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // a push that meets resistance and then assistance: dwell, push, release, passive
    let mut total = 0;
    for k in 0..600 {
        let t = k as f64 * 1e-3;
        let torque = if t < 0.4 { -2.0 } else { 0.5 };
        inst.set_real(&[102, 100], &[torque, (94.0 - 5.0 * t) * DEG])
            .unwrap();
        let before = allocations();
        inst.do_step(t, 1e-3).unwrap();
        total += allocations() - before;
    }
    assert_eq!(inst.outputs().stage, 2, "the controller released the lever");
    assert_eq!(total, 0);
}
