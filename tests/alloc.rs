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

// ---------------------------------------------------------------- the whole cycle, both shells

use shift_robot::fmu::schema::by_name;
use std::ffi::{c_char, c_void, CString};

fn vr<M: FmuModel>(name: &str) -> u32 {
    by_name(M::VARIABLES, name)
        .unwrap_or_else(|| panic!("{name}"))
        .vr
}

/// One communication step as an importer makes it: set the inputs, step, read the outputs.
trait Cycle {
    /// Set the Reals and Booleans, step from `t` by `h`, get Reals, Integers and Booleans.
    fn cycle(&self, reals: &[(u32, f64)], bools: &[(u32, bool)], t: f64, h: f64, reads: &Reads);
}

/// What a cycle reads.
struct Reads {
    reals: Vec<u32>,
    ints: Vec<u32>,
    bools: Vec<u32>,
}

struct Shell2<M>(*mut c_void, std::marker::PhantomData<M>);
struct Shell3<M>(*mut c_void, std::marker::PhantomData<M>);

fn resources() -> CString {
    CString::new(format!("{}/", default_resources_dir().display())).unwrap()
}

impl<M: FmuModel> Shell2<M> {
    /// An initialized Co-Simulation instance through the FMI 2.0 shims, with `start` set.
    fn new(start: &[(u32, f64)]) -> Self {
        use shift_robot::fmi2::ffi::*;
        let cb = Box::leak(Box::new(fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }));
        let guid = CString::new(guid::<M>()).unwrap();
        let uri = CString::new(format!("file://{}", default_resources_dir().display())).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance (leaked).
        unsafe {
            let c = fmi2Instantiate::<M>(
                c"alloc".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                cb,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(fmi2SetupExperiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            for (v, x) in start {
                assert_eq!(fmi2SetReal::<M>(c, v, 1, x), fmi2OK);
            }
            assert_eq!(fmi2EnterInitializationMode::<M>(c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode::<M>(c), fmi2OK);
            Shell2(c, Default::default())
        }
    }
}

impl<M: FmuModel> Cycle for Shell2<M> {
    fn cycle(&self, reals: &[(u32, f64)], bools: &[(u32, bool)], t: f64, h: f64, r: &Reads) {
        use shift_robot::fmi2::ffi::*;
        let c = self.0;
        let (mut x, mut i, mut b) = ([0.0; 8], [0; 8], [0; 8]);
        // SAFETY: a live instance and arrays of the lengths passed.
        unsafe {
            for (v, val) in reals {
                assert_eq!(fmi2SetReal::<M>(c, v, 1, val), fmi2OK);
            }
            for (v, val) in bools {
                assert_eq!(fmi2SetBoolean::<M>(c, v, 1, &(*val as i32)), fmi2OK);
            }
            assert_eq!(fmi2DoStep::<M>(c, t, h, 1), fmi2OK);
            let n = (r.reals.len(), r.ints.len(), r.bools.len());
            assert_eq!(
                fmi2GetReal::<M>(c, r.reals.as_ptr(), n.0, x.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(
                fmi2GetInteger::<M>(c, r.ints.as_ptr(), n.1, i.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(
                fmi2GetBoolean::<M>(c, r.bools.as_ptr(), n.2, b.as_mut_ptr()),
                fmi2OK
            );
        }
    }
}

impl<M: FmuModel> Shell3<M> {
    /// An initialized Co-Simulation instance through the FMI 3.0 shims, with `start` set.
    fn new(start: &[(u32, f64)]) -> Self {
        use shift_robot::fmi3::exported::*;
        let token = CString::new(shift_robot::fmi3::xml::instantiation_token::<M>()).unwrap();
        let res = resources();
        // SAFETY: valid strings; no logger.
        unsafe {
            let c = fmi3InstantiateCoSimulation::<M>(
                c"alloc".as_ptr() as *const c_char,
                token.as_ptr(),
                res.as_ptr(),
                0,
                0,
                0,
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            );
            assert!(!c.is_null());
            for (v, x) in start {
                assert_eq!(fmi3SetFloat64::<M>(c, v, 1, x, 1), 0);
            }
            assert_eq!(fmi3EnterInitializationMode::<M>(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi3ExitInitializationMode::<M>(c), 0);
            Shell3(c, Default::default())
        }
    }
}

impl<M: FmuModel> Cycle for Shell3<M> {
    fn cycle(&self, reals: &[(u32, f64)], bools: &[(u32, bool)], t: f64, h: f64, r: &Reads) {
        use shift_robot::fmi3::exported::*;
        let c = self.0;
        let (mut x, mut i, mut b) = ([0.0; 8], [0; 8], [0u8; 8]);
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live instance and arrays of the lengths passed.
        unsafe {
            for (v, val) in reals {
                assert_eq!(fmi3SetFloat64::<M>(c, v, 1, val, 1), 0);
            }
            for (v, val) in bools {
                assert_eq!(fmi3SetBoolean::<M>(c, v, 1, &(*val as u8), 1), 0);
            }
            let s = fmi3DoStep::<M>(c, t, h, 1, &mut ev, &mut term, &mut early, &mut last);
            assert_eq!(s, 0);
            let n = (r.reals.len(), r.ints.len(), r.bools.len());
            assert_eq!(
                fmi3GetFloat64::<M>(c, r.reals.as_ptr(), n.0, x.as_mut_ptr(), n.0),
                0
            );
            assert_eq!(
                fmi3GetInt32::<M>(c, r.ints.as_ptr(), n.1, i.as_mut_ptr(), n.1),
                0
            );
            assert_eq!(
                fmi3GetBoolean::<M>(c, r.bools.as_ptr(), n.2, b.as_mut_ptr(), n.2),
                0
            );
        }
    }
}

/// The robot's cycle over an active push (the rod moves the lever), the lock, and the passive
/// process that follows (reversals, sticking, the skip into S): allocations per cycle.
fn robot_cycles(fmu: &dyn Cycle) -> usize {
    type M = ShiftRobot;
    let (x, y, locked) = (vr::<M>("x"), vr::<M>("y"), vr::<M>("locked"));
    let reads = Reads {
        reals: vec![
            vr::<M>("phi1"),
            vr::<M>("joint_angle"),
            vr::<M>("robot_torque"),
        ],
        ints: vec![vr::<M>("gear")],
        bools: vec![vr::<M>("settled")],
    };
    let x_of = |q: f64| shift_robot::physics::kinematics::x_for_lever_angle(&Default::default(), q);
    let mut total = 0;
    for k in 0..1500 {
        let t = k as f64 * 1e-3;
        // push from 78 deg toward 76.3 deg for 0.2 s, then lock
        let q = (78.0 - (1.7 * t / 0.2).min(1.7)) * DEG;
        let before = allocations();
        fmu.cycle(
            &[(x, x_of(q)), (y, 0.0)],
            &[(locked, t >= 0.2)],
            t,
            1e-3,
            &reads,
        );
        total += allocations() - before;
    }
    total
}

/// The controller's cycle over a push that meets resistance and then assistance.
fn controller_cycles(fmu: &dyn Cycle) -> usize {
    type M = RigControllerFmu;
    let (torque, phi1, joint) = (
        vr::<M>("robot_torque"),
        vr::<M>("phi1"),
        vr::<M>("joint_angle"),
    );
    let reads = Reads {
        reals: vec![vr::<M>("x"), vr::<M>("y")],
        ints: vec![vr::<M>("stage")],
        bools: vec![vr::<M>("locked")],
    };
    let mut total = 0;
    for k in 0..600 {
        let t = k as f64 * 1e-3;
        let tq = if t < 0.4 { -2.0 } else { 0.5 };
        let reals = [
            (torque, tq),
            (phi1, (94.0 - 5.0 * t) * DEG),
            (joint, 180.0 * DEG),
        ];
        let before = allocations();
        fmu.cycle(&reals, &[], t, 1e-3, &reads);
        total += allocations() - before;
    }
    total
}

#[test]
fn the_whole_step_cycle_allocates_nothing_through_either_shell_for_either_fmu() {
    let phi0 = [(vr::<ShiftRobot>("phi0"), 78.0 * DEG)];
    // the counter sees the shims' allocations: instantiation allocates
    let before = allocations();
    let robot2 = Shell2::<ShiftRobot>::new(&phi0);
    assert!(
        allocations() > before,
        "the counter counts the FMU's allocations"
    );
    let robot3 = Shell3::<ShiftRobot>::new(&phi0);
    assert_eq!(robot_cycles(&robot2), 0, "ShiftRobot, FMI 2.0");
    assert_eq!(robot_cycles(&robot3), 0, "ShiftRobot, FMI 3.0");
    let ctrl2 = Shell2::<RigControllerFmu>::new(&[]);
    let ctrl3 = Shell3::<RigControllerFmu>::new(&[]);
    assert_eq!(controller_cycles(&ctrl2), 0, "RigController, FMI 2.0");
    assert_eq!(controller_cycles(&ctrl3), 0, "RigController, FMI 3.0");
}

#[test]
fn setting_the_base_acceleration_at_every_step_allocates_nothing() {
    let mut inst = instance::<ShiftRobot>();
    inst.set_real(&[14], &[76.3 * DEG]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let (ax, ay) = (vr::<ShiftRobot>("base_ax"), vr::<ShiftRobot>("base_ay"));
    let mut allocating = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        let before = allocations();
        inst.set_real(
            &[ax, ay],
            &[-3.0 * (20.0 * t).sin(), 2.0 * (35.0 * t).cos()],
        )
        .unwrap();
        inst.do_step(t, 1e-3).unwrap();
        let n = allocations() - before;
        if n > 0 {
            allocating.push((k, n));
        }
    }
    assert!(
        allocating.is_empty(),
        "steps that allocated: {allocating:?}"
    );
}
