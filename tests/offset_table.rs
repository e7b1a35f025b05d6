//! The radius table for a changed ball by the offset rule ([`RadiusTable::for_ball`]): on the
//! shipped plate and on measured (noisy, smoothed) plates it equals the table built for that ball
//! (the sweep, and the direct tangency rule) to 1e-10 m in R, with the same gears and crests;
//! where the rule cannot hold (two-point contact, a bend the larger ball fits) it is refused and
//! the table is built.

use shift_robot::physics::detent::{radius_exact, RadiusTable, EXTENSION};
use shift_robot::physics::smoothing::smooth_profile;
use shift_robot::physics::{default_resources_dir, Detent, DetentParams, Profile, DEG};
use std::sync::Arc;
mod plates;

fn shipped() -> Profile {
    Profile::load(&default_resources_dir().join("detent_profile.csv")).unwrap()
}

/// The largest difference in R (m) and R' (m/rad) between two tables over the offset table's
/// range, at every node of `built` and halfway between them.
fn largest_difference(offset: &RadiusTable, built: &RadiusTable) -> (f64, f64) {
    let (lo, hi) = offset.alpha_range();
    let (b_lo, b_hi) = built.alpha_range();
    assert_eq!((lo, hi), (b_lo, b_hi), "the build's range");
    let (mut dr, mut dslope) = (0.0f64, 0.0f64);
    let n = ((hi - lo) / (0.002 * DEG)) as usize;
    for k in 0..=n {
        let a = (lo + k as f64 * 0.002 * DEG).min(hi);
        let (r0, s0, _) = offset.eval(a).unwrap();
        let (r1, s1, _) = built.eval(a).unwrap();
        dr = dr.max((r0 - r1).abs());
        dslope = dslope.max((s0 - s1).abs());
    }
    (dr, dslope)
}

/// The largest error (m/rad) of a table's slope against the exact tangency rule, at the angles
/// `lo + 0.37 k step` over its range, which fall at every phase of the cells of any table.
fn slope_error(profile: &Profile, table: &RadiusTable, ball: f64) -> f64 {
    use shift_robot::physics::detent::R_TABLE_STEP;
    let (lo, hi) = table.alpha_range();
    let mut worst = 0.0f64;
    let mut k = 0;
    loop {
        let a = lo + 0.37 * k as f64 * R_TABLE_STEP;
        if a > hi {
            return worst;
        }
        if let Some((_, exact)) = radius_exact(profile, ball, a) {
            worst = worst.max((table.eval(a).unwrap().1 - exact).abs());
        }
        k += 1;
    }
}

fn check_plate(profile: &Profile, base_ball: f64, deltas: &[f64], direct: bool) {
    let base = Arc::new(RadiusTable::new(profile, base_ball).unwrap());
    for &d in deltas {
        let ball = base_ball + d;
        let offset = base.for_ball(ball).expect("the rule holds on this plate");
        assert!(offset.is_offset());
        let built = RadiusTable::new(profile, ball).unwrap();
        let (dr, dslope) = largest_difference(&offset, &built);
        assert!(
            dr < 1e-10,
            "{}: ball {ball}: R differs by {dr} m",
            profile.source
        );
        // each node is the new ball's exact R at its own angle (the rule moves the base's node
        // along its normal, with no interpolation)
        let nodes = offset.nodes();
        for &(angle, r, _) in nodes.iter().step_by(97) {
            let exact = radius_exact(profile, ball, angle).unwrap();
            assert!(
                (r - exact.0).abs() < 1e-12,
                "{}: ball {ball}: the node at {} deg has R {r}, the tangency rule {}",
                profile.source,
                angle / DEG,
                exact.0
            );
        }
        // between nodes the two tables' slopes differ by at most the build's own error twice
        // (against the exact rule, at every phase of its cells)
        let own = slope_error(profile, &built, ball);
        assert!(
            dslope <= 2.0 * own,
            "{}: ball {ball}: R' differs by {dslope} m/rad, the build's own error is {own}",
            profile.source
        );
        if direct {
            let reference = RadiusTable::new_direct(profile, ball).unwrap();
            let (dr, _) = largest_difference(&offset, &reference);
            assert!(
                dr < 1e-10,
                "ball {ball}: R differs from the direct rule by {dr} m"
            );
        }
        // the detents agree: gears, depths and crests
        let params = DetentParams {
            ball_radius: ball,
            ..DetentParams::default()
        };
        let a = Detent::from_table(Arc::new(offset), params, "offset").unwrap();
        let b = Detent::from_table(Arc::new(built), params, "built").unwrap();
        assert_eq!(a.gears.len(), b.gears.len());
        for (g, h) in a.gears.iter().zip(&b.gears) {
            assert_eq!(g.name, h.name);
            // a notch is a flat minimum: its angle, located on either interpolant, moves by
            // ~1e-9 rad for a 1e-12 m change of R
            assert!(
                (g.notch - h.notch).abs() < 1e-8,
                "{} notch {} {}",
                g.name,
                g.notch,
                h.notch
            );
            assert!(
                (g.depth - h.depth).abs() < 1e-10,
                "{} depth {} {}",
                g.name,
                g.depth,
                h.depth
            );
        }
        for (c, e) in a.crests.iter().zip(&b.crests) {
            assert!((c - e).abs() < 1e-8, "crest {c} {e}");
        }
    }
}

#[test]
fn a_changed_ball_on_the_shipped_plate_gives_the_built_table_to_1e_10_m() {
    let deltas = [-100e-6, -20e-6, -5e-6, -1e-7, 1e-7, 5e-6, 20e-6, 100e-6];
    check_plate(&shipped(), 0.0015, &deltas, false);
    // and against the direct tangency rule for two of them
    check_plate(&shipped(), 0.0015, &[-20e-6, 20e-6], true);
}

#[test]
fn a_changed_ball_on_measured_plates_gives_the_built_table_to_1e_10_m() {
    for (sigma, seed) in [(5e-6, 1), (20e-6, 7)] {
        let text = plates::noisy_profile_text(sigma, seed);
        let noisy = Profile::parse(&text, &format!("noisy-{sigma}-{seed}.csv")).unwrap();
        let smoothed = smooth_profile(&noisy, sigma);
        check_plate(&smoothed, 0.0015, &[-20e-6, -5e-6, 5e-6, 20e-6], false);
    }
}

#[test]
fn an_offset_of_an_offset_is_the_offset_of_its_base() {
    let base = Arc::new(RadiusTable::new(&shipped(), 0.0015).unwrap());
    let once = Arc::new(base.for_ball(0.00151).unwrap());
    let twice = once.for_ball(0.00152).unwrap();
    let direct = base.for_ball(0.00152).unwrap();
    assert_eq!(twice.alpha_range(), direct.alpha_range());
    assert_eq!(twice.r_values(), direct.r_values());
}

#[test]
fn the_rule_is_refused_where_the_ball_touches_twice_or_would_fit_a_bend() {
    // a circular plate with a rounded notch 1.2 mm wide for a 3 mm ball: two-point contact
    let mut text = String::from("x_mm,y_mm\n");
    for i in 0..=2000 {
        let a = (40.0 + 60.0 * i as f64 / 2000.0) * DEG;
        let d = ((a / DEG - 70.0) * 115.0 * DEG / 1.2e0).abs();
        let depth = if d < 1.0 { 1.0 * (1.0 - d * d) } else { 0.0 };
        let rho = 115.0 + depth;
        text += &format!("{},{}\n", rho * a.cos(), rho * a.sin());
    }
    let plate = Profile::parse(&text, "narrow.csv").unwrap();
    let table = Arc::new(RadiusTable::new(&plate, 0.0015).unwrap());
    assert!(
        table.for_ball(0.00151).is_none(),
        "two-point contact: no offset"
    );
    let built = Detent::plate_table_from(
        &table,
        &plate,
        &plate.dimensions(),
        &DetentParams {
            ball_radius: 0.00151,
            ..DetentParams::default()
        },
        None,
    )
    .unwrap();
    assert!(!built.is_offset(), "the table is built instead");
    // the shipped plate's sharpest bend toward the ball fits a ball of some radius: no offset to
    // it or beyond
    let shipped = Arc::new(RadiusTable::new(&shipped(), 0.0015).unwrap());
    assert!(shipped.for_ball(0.0015 + 100e-6).is_some());
    assert!(shipped.for_ball(0.05).is_none());
    // a smaller ball's range is wider: the built table's nodes past its own range reach over it
    // for a ball up to EXTENSION smaller, and not for one much smaller
    let smaller = |f: f64| shipped.for_ball(0.0015 * (1.0 - f));
    assert!(smaller(0.95 * EXTENSION).is_some());
    assert!(smaller(1.5 * EXTENSION).is_none());
    // a table built by the direct rule knows nothing of its contacts: no offset either
    let direct = Arc::new(RadiusTable::new_direct(&shipped_profile_small(), 0.0015).unwrap());
    assert!(direct.for_ball(0.00151).is_none());
}

/// A short arc plate (cheap for the direct rule).
fn shipped_profile_small() -> Profile {
    let mut text = String::from("x_mm,y_mm\n");
    for i in 0..=200 {
        let a = (60.0 + 10.0 * i as f64 / 200.0) * DEG;
        text += &format!("{},{}\n", 115.0 * a.cos(), 115.0 * a.sin());
    }
    Profile::parse(&text, "arc.csv").unwrap()
}

/// A ShiftRobot FMU instance (FMI 2.0 Co-Simulation, the crate's resources) run through ND to
/// 1 s with the ball `ball`; given `inst`, that instance is reset and re-initialized instead.
fn fmu_nd_phi1(
    inst: Option<shift_robot::fmu::instance::Instance<shift_robot::model::ShiftRobot>>,
    ball: f64,
) -> (
    f64,
    shift_robot::fmu::instance::Instance<shift_robot::model::ShiftRobot>,
) {
    use shift_robot::fmu::schema::by_name;
    use shift_robot::fmus::shift_robot::variables::VARIABLES;
    use shift_robot::model::scenario::Process;
    let vr = |n: &str| by_name(VARIABLES, n).unwrap().vr;
    let mut inst = match inst {
        Some(mut i) => {
            i.reset().unwrap();
            i
        }
        None => shift_robot::fmi2::new_instance::<shift_robot::model::ShiftRobot>(
            "offset",
            shift_robot::fmu::instance::FmuKind::CoSimulation,
            &shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>(),
            Some(&format!("file://{}", default_resources_dir().display())),
            false,
        )
        .unwrap(),
    };
    inst.set_real(
        &[vr("phi0"), vr("detent_ball_radius")],
        &[Process::ND.phi0(), ball],
    )
    .unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    for k in 0..1000 {
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let mut phi1 = [0.0];
    inst.get_real(&[vr("phi1")], &mut phi1).unwrap();
    (phi1[0], inst)
}

#[test]
fn the_fmu_given_a_new_ball_after_a_reset_runs_as_a_fresh_instance_with_that_ball() {
    let (_, used) = fmu_nd_phi1(None, 0.0015);
    let (reused, _) = fmu_nd_phi1(Some(used), 0.001505);
    let (fresh, _) = fmu_nd_phi1(None, 0.001505);
    // the tables agree to 1e-11 m; the lever angle after ND to within 1e-8 rad
    assert!(
        (reused - fresh).abs() < 1e-8,
        "reused {reused}, fresh {fresh}"
    );
}
