//! The shifter in a vehicle through the native model: shock and vibration load tests, and a
//! recorded acceleration driven through a run.

use shift_robot::model::scenario::{self, Process};
use shift_robot::model::vehicle::{self, BaseSignal, Psd};
use shift_robot::model::{Config, Inputs, ShiftRobot};
use shift_robot::ode::Tolerances;
use shift_robot::physics::{default_resources_dir, load_detent, BaseAccel, Detent, DetentParams};
use std::sync::Arc;

fn detent() -> Arc<Detent> {
    let profile = default_resources_dir().join("detent_profile.csv");
    Arc::new(load_detent(&profile, DetentParams::default()).unwrap())
}

fn all_gears(cfg: &Config, det: &Arc<Detent>, signal: &BaseSignal) -> Vec<vehicle::LoadOutcome> {
    (0..det.gears.len())
        .map(|g| vehicle::load_test(cfg, det.clone(), g, signal, 0.5).unwrap())
        .collect()
}

#[test]
fn a_weak_shock_leaves_every_gear_held_with_the_robot_and_without() {
    let det = detent();
    let pulse = BaseSignal::half_sine(5.0, 0.006, vehicle::direction("-x").unwrap(), 0.0);
    for robot in [true, false] {
        let cfg = Config {
            robot_attached: robot,
            ..Default::default()
        };
        for o in all_gears(&cfg, &det, &pulse) {
            assert!(o.held && o.settled, "{o:?}");
            assert!(o.excursion_deg < 1.5, "{o:?}");
            assert_eq!(o.end_stop_hits, 0);
        }
    }
}

/// A pulse shorter than the event-time tolerance (1 ps, against 1e-13 s): each of its ramps
/// spans less than the tolerance, so the time a ramp stops holding the lever is located to a
/// bracket wider than the ramp. The lever must be released past that time, where the torques no
/// longer hold it; released before it, a lever resting on a stop stuck there again and was
/// released again, forever (`shock --duration-ms 1e-9 --direction -x` never ended). Such a pulse
/// carries no impulse to speak of, so each case ends as with none at all.
#[test]
fn a_shock_shorter_than_the_event_tolerance_ends_and_leaves_every_gear_as_no_shock_does() {
    let det = detent();
    let (tx, rx) = std::sync::mpsc::channel();
    let worker = {
        let det = det.clone();
        std::thread::spawn(move || {
            for dir in ["+x", "-x", "+y", "-y"] {
                let dir = vehicle::direction(dir).unwrap();
                for robot in [true, false] {
                    let cfg = Config {
                        robot_attached: robot,
                        ..Default::default()
                    };
                    let pulse = BaseSignal::half_sine(500.0, 1e-12, dir, 0.0);
                    let none = BaseSignal::half_sine(0.0, 0.006, dir, 0.0);
                    tx.send((all_gears(&cfg, &det, &pulse), all_gears(&cfg, &det, &none)))
                        .unwrap();
                }
            }
        })
    };
    for _ in 0..8 {
        let (short, none) = rx
            .recv_timeout(std::time::Duration::from_secs(120))
            .expect("a 1 ps shock's load test did not end within 2 minutes");
        for (o, n) in short.iter().zip(&none) {
            assert!(o.held && o.settled && o.end_stop_hits == 0, "{o:?}");
            assert!(
                (o.final_angle_deg - n.final_angle_deg).abs() < 1e-9,
                "{o:?} {n:?}"
            );
            assert!(
                (o.excursion_deg - n.excursion_deg).abs() < 1e-9,
                "{o:?} {n:?}"
            );
        }
    }
    worker.join().unwrap();
}

/// The load test watches the lever at its events too, where its angle has its extremes: a lever
/// that rattles against its end stop (S with the robot, under the default vibration along +X)
/// has the stop's distance from the notch as its largest excursion, exactly, where the samples
/// every 0.1 ms alone came short of it by what the lever travels between two of them. And the
/// run watched at its events is the same run as the one that is not.
#[test]
fn the_load_tests_excursion_reaches_the_end_stop_the_lever_hits_exactly() {
    let det = detent();
    let series = Psd::iso_16750_3_vehicle_body()
        .synthesize(5.0, 8192.0, 1)
        .unwrap();
    let signal = BaseSignal::along(&series, 8192.0, vehicle::direction("+x").unwrap(), 0.0);
    let s = det.gears.len() - 1;
    let o = vehicle::load_test(&Config::default(), det.clone(), s, &signal, 0.5).unwrap();
    assert!(o.end_stop_hits > 0 && o.lock_hits > 0, "it rattles: {o:?}");
    let stop = (det.gears[s].notch - det.end_stops().0) / shift_robot::physics::DEG;
    assert!(
        (o.excursion_deg - stop).abs() < 1e-12,
        "{o:?} against the stop at {stop} deg"
    );
    // the same run with and without the events watched
    let run = |at_events: bool| {
        let mut m = ShiftRobot::new(
            Config {
                phi0: det.gears[s].notch,
                ..Default::default()
            },
            det.clone(),
            Inputs::default(),
        )
        .unwrap();
        let mut seen = 0;
        vehicle::drive(&mut m, &signal, 2.0, 1e-3, at_events, |_| seen += 1).unwrap();
        (*m.state(), seen)
    };
    let ((watched, with_events), (not, samples)) = (run(true), run(false));
    assert_eq!(format!("{watched:?}"), format!("{not:?}"));
    assert!(
        with_events > samples + 10,
        "{with_events} against {samples}"
    );
}

/// `settled` says whether the lever is at rest now: a lever resting in D that a shock shakes
/// loose is not settled while it moves (its settle time -1), and settles again where it next
/// comes to rest, its settle time then that moment from the start of the passive process. It
/// used to stay settled from the first rest on, through the whole motion the shock caused.
#[test]
fn a_lever_a_shock_shakes_loose_is_not_settled_while_it_moves_and_settles_again_where_it_rests() {
    let det = detent();
    let cfg = Config {
        phi0: det.gears[3].notch,
        robot_attached: false,
        ..Default::default()
    };
    let mut m = ShiftRobot::new(cfg, det.clone(), Inputs::default()).unwrap();
    m.advance(0.3).unwrap();
    let rest = *m.state();
    assert!(
        rest.settled && (0.0..0.3).contains(&rest.settle_time),
        "{rest:?}"
    );
    let pulse = BaseSignal::half_sine(300.0, 0.02, vehicle::direction("-x").unwrap(), 0.4);
    let mut samples = Vec::new();
    vehicle::drive(&mut m, &pulse, 2.0, 1e-4, true, |o| {
        samples.push((o.time, o.phi1_dot, o.settled, o.settle_time))
    })
    .unwrap();
    for &(t, qd, settled, settle_time) in &samples {
        if qd != 0.0 {
            assert!(
                !settled && settle_time == -1.0,
                "moving at t = {t}: {settled} {settle_time}"
            );
        }
        if settled {
            assert!(
                qd == 0.0 && settle_time >= 0.0,
                "settled at t = {t}: {qd} {settle_time}"
            );
        }
    }
    let last_moving = samples
        .iter()
        .rev()
        .find(|s| s.1 != 0.0)
        .expect("the shock moves it")
        .0;
    assert!(last_moving > 0.4, "{last_moving}");
    let end = *m.state();
    assert!(end.settled, "{end:?}");
    let resting_again = samples
        .iter()
        .find(|s| s.0 > last_moving && s.2)
        .expect("a sample at rest after the motion")
        .0;
    assert!(
        (last_moving..=resting_again).contains(&end.settle_time),
        "settled again at {} s, between {last_moving} and {resting_again} s",
        end.settle_time
    );
}

#[test]
fn iso_16750_3s_body_shock_throws_the_bare_lever_out_of_d_and_the_excursion_grows_with_the_peak() {
    let det = detent();
    let cfg = Config {
        robot_attached: false,
        ..Default::default()
    };
    let dir = vehicle::direction("-x").unwrap();
    let excursion = |peak: f64| {
        let pulse = BaseSignal::half_sine(peak, 0.006, dir, 0.0);
        vehicle::load_test(&cfg, det.clone(), 3, &pulse, 0.5).unwrap()
    };
    let strong = excursion(500.0);
    assert!(!strong.held, "{strong:?}");
    let steps: Vec<f64> = [10.0, 20.0, 40.0, 80.0]
        .iter()
        .map(|p| excursion(*p).excursion_deg)
        .collect();
    assert!(steps.windows(2).all(|w| w[1] > w[0]), "{steps:?}");
}

#[test]
fn after_a_shock_energy_and_dissipation_balance_again_to_the_integration_accuracy() {
    // while the base accelerates the effective field does work; once it is at rest again the
    // mechanical energy plus what friction and the impacts took stays constant. The integrator
    // keeps it to its own accuracy (about 10-20 rel-tol), so the imbalance must shrink with the
    // tolerance: an inconsistent energy account would leave a floor
    let imbalance = |rel: f64| {
        let cfg = Config {
            phi0: Process::ND.phi0(),
            tol: Tolerances { rel, abs: 1e-14 },
            ..Default::default()
        };
        let pulse = BaseSignal::half_sine(200.0, 0.01, vehicle::direction("+y").unwrap(), 0.05);
        let mut m = ShiftRobot::new(cfg, detent(), Inputs::default()).unwrap();
        let mut after = Vec::new();
        vehicle::drive(&mut m, &pulse, 1.0, 1e-3, false, |o| {
            if o.time > 0.07 {
                after.push(o.energy + o.dissipated_energy)
            }
        })
        .unwrap();
        let e0 = after[0];
        after.iter().map(|e| (e - e0).abs()).fold(0.0, f64::max) / e0.abs().max(1.0)
    };
    let (coarse, fine) = (imbalance(1e-9), imbalance(1e-11));
    assert!(
        fine < 1e-8,
        "energy + dissipation drift by {fine:e} at rel-tol 1e-11"
    );
    assert!(
        fine < coarse / 5.0,
        "the imbalance does not shrink with the tolerance: {coarse:e} at 1e-9, {fine:e} at 1e-11"
    );
}

#[test]
fn a_constant_signal_is_the_same_run_as_the_constant_input() {
    let det = detent();
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let base = BaseAccel { ax: -1.5, ay: 2.0 };
    let by_signal = scenario::run_on_base(
        &cfg,
        det.clone(),
        &BaseSignal::constant(base),
        1.5,
        1e-3,
        |_| {},
    )
    .unwrap();
    let mut m = ShiftRobot::new(
        cfg,
        det,
        Inputs {
            base,
            ..Inputs::default()
        },
    )
    .unwrap();
    m.advance(1.5).unwrap();
    assert_eq!(
        by_signal.final_angle_deg,
        m.outputs().phi1 / shift_robot::physics::DEG
    );
    assert_eq!(by_signal.end_stop_hits, m.state().end_hits);
}

#[test]
fn a_recorded_ramp_is_followed_between_its_samples() {
    // a signal in three samples and the same signal in 301: the run is the same to the
    // integrator's tolerance (every piece is a linear ramp, exact in both)
    let det = detent();
    let cfg = Config {
        phi0: Process::DS.phi0(),
        ..Default::default()
    };
    let a = |t: f64| BaseAccel {
        ax: if t < 0.3 {
            -10.0 * t
        } else {
            -3.0 + 10.0 * (t - 0.3)
        },
        ay: 0.0,
    };
    let coarse = BaseSignal::new(vec![0.0, 0.3, 0.6], [0.0, 0.3, 0.6].map(a).to_vec()).unwrap();
    let ts: Vec<f64> = (0..=300).map(|i| i as f64 * 0.002).collect();
    let fine = BaseSignal::new(ts.clone(), ts.iter().map(|t| a(*t)).collect()).unwrap();
    let run = |s: &BaseSignal| {
        let mut q = Vec::new();
        scenario::run_on_base(&cfg, det.clone(), s, 1.0, 1e-3, |o| q.push(o.phi1)).unwrap();
        q
    };
    let (qc, qf) = (run(&coarse), run(&fine));
    assert_eq!(qc.len(), qf.len());
    let worst = qc
        .iter()
        .zip(&qf)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6, "{worst}");
}

#[test]
fn the_vibration_signal_along_a_direction_carries_the_profiles_rms() {
    let psd = Psd::iso_16750_3_vehicle_body();
    let x = psd.synthesize(2.0, 4096.0, 3).unwrap();
    let s = BaseSignal::along(&x, 4096.0, vehicle::direction("90").unwrap(), 0.0);
    let ay: Vec<f64> = s.samples().map(|(_, a)| a.ay).collect();
    let rms = (ay.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    assert!((rms / psd.rms() - 1.0).abs() < 0.01, "{rms}");
    assert!(s
        .samples()
        .all(|(_, a)| a.ax.abs() < 1e-12 * psd.rms() * 10.0));
}

#[test]
fn the_vibration_tests_held_gear_and_excursion_are_converged_at_the_default_tolerance() {
    // The ISO body vibration (seed 1, 5 s at 8192 Hz) along each axis, in every gear, with the
    // robot and without, at the default tolerance and at one 100 times finer: whether the lever
    // held its gear, the gear it ended in and its largest excursion are the same. (Not the end-stop
    // count: a lever that rattles between its end stop and the self-lock block, in S with the
    // robot, is an impact oscillator whose number of impacts a last bit changes; model.md 13. Its
    // excursion is the stop's distance, which the load test sees at the impacts.)
    let det = detent();
    let series = Psd::iso_16750_3_vehicle_body()
        .synthesize(5.0, 8192.0, 1)
        .unwrap();
    let fine = Tolerances {
        rel: 1e-10,
        abs: 1e-12,
    };
    let mut cases = 0;
    for dir in ["+x", "-x", "+y", "-y"] {
        let signal = BaseSignal::along(&series, 8192.0, vehicle::direction(dir).unwrap(), 0.0);
        for robot in [true, false] {
            let at = |tol: Tolerances| Config {
                robot_attached: robot,
                tol,
                ..Default::default()
            };
            let default = all_gears(&at(Tolerances::default()), &det, &signal);
            let finer = all_gears(&at(fine), &det, &signal);
            for (a, b) in default.iter().zip(&finer) {
                assert_eq!(
                    (a.held, &a.final_gear),
                    (b.held, &b.final_gear),
                    "{dir}: {a:?} {b:?}"
                );
                assert!(
                    (a.excursion_deg - b.excursion_deg).abs() < 1e-4,
                    "{dir}: {a:?} {b:?}"
                );
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 4 * 2 * det.gears.len());
}
