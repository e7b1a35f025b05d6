//! The shifter in a vehicle (docs/model.md section 9): a base acceleration given in time (a
//! recorded one, a half-sine shock pulse, or random vibration synthesized from an acceleration
//! PSD), how a run is driven through it, and the load test that applies one to the lever at
//! rest in each gear and reports whether it held.

use super::hybrid::{Config, Inputs, ModelError, ShiftRobot};
use super::settings::MAX_BASE_ACCELERATION;
use crate::physics::kinematics::BaseAccel;
use crate::physics::{Detent, DEG};
use crate::random::Random;
use std::path::Path;
use std::sync::Arc;

/// A base acceleration sampled in time: linear between samples, held before the first and
/// after the last.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseSignal {
    times: Vec<f64>,
    values: Vec<BaseAccel>,
}

/// The columns of a recorded base acceleration (CSV).
pub const BASE_COLUMNS: [&str; 3] = ["time_s", "ax_mps2", "ay_mps2"];

impl BaseSignal {
    /// A signal from its samples: strictly increasing finite times, finite values.
    pub fn new(times: Vec<f64>, values: Vec<BaseAccel>) -> Result<BaseSignal, String> {
        if times.is_empty() || times.len() != values.len() {
            return Err(format!(
                "a base acceleration needs one value per sample time and at least one sample ({} times, {} values)",
                times.len(),
                values.len()
            ));
        }
        if let Some(i) = (0..times.len()).find(|&i| {
            !times[i].is_finite()
                || !values[i].ax.is_finite()
                || !values[i].ay.is_finite()
                || (i > 0 && times[i] <= times[i - 1])
        }) {
            return Err(format!(
                "sample {i} of the base acceleration (t = {} s, a = ({}, {}) m/s2) is not finite or not after the one before",
                times[i], values[i].ax, values[i].ay
            ));
        }
        Ok(BaseSignal { times, values })
    }

    /// A recorded acceleration: CSV `time_s,ax_mps2,ay_mps2` (m/s² in the lever plane, X and Y
    /// of docs/model.md). Errors name `file` and the line.
    pub fn parse_csv(text: &str, file: &str) -> Result<BaseSignal, String> {
        let rows = crate::csv_file::read(text, file, &BASE_COLUMNS)?;
        if rows.is_empty() {
            return Err(format!(
                "{file}: no samples after the header `{}`",
                BASE_COLUMNS.join(",")
            ));
        }
        crate::csv_file::increasing(&rows, file, (0, "time_s"), "after")?;
        // the model's input range (the FMU's base_ax and base_ay)
        for (line, v) in &rows {
            for (name, a) in [("ax_mps2", v[1]), ("ay_mps2", v[2])] {
                if a.abs() > MAX_BASE_ACCELERATION {
                    return Err(format!(
                        "{file}:{line}: {name} = {a} is beyond {MAX_BASE_ACCELERATION} m/s2 (1000 g), the base acceleration the model takes"
                    ));
                }
            }
        }
        let times = rows.iter().map(|r| r.1[0]).collect();
        let values = rows
            .iter()
            .map(|r| BaseAccel {
                ax: r.1[1],
                ay: r.1[2],
            })
            .collect();
        BaseSignal::new(times, values)
    }

    /// Read [`Self::parse_csv`]'s format from `path`.
    pub fn load_csv(path: &Path) -> Result<BaseSignal, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        BaseSignal::parse_csv(&text, &path.display().to_string())
    }

    /// A constant acceleration.
    pub fn constant(a: BaseAccel) -> BaseSignal {
        BaseSignal {
            times: vec![0.0],
            values: vec![a],
        }
    }

    /// Samples `values` (m/s²) at `rate` (Hz) from time `start`, along the unit direction
    /// `dir`, zero before and after.
    pub fn along(values: &[f64], rate: f64, dir: BaseAccel, start: f64) -> BaseSignal {
        let n = values.len();
        let mut times = Vec::with_capacity(n + 2);
        let mut out = Vec::with_capacity(n + 2);
        let scaled = |v: f64| BaseAccel {
            ax: v * dir.ax,
            ay: v * dir.ay,
        };
        times.push(start);
        out.push(BaseAccel::REST);
        for (i, v) in values.iter().enumerate() {
            times.push(start + (i + 1) as f64 / rate);
            out.push(scaled(*v));
        }
        times.push(start + (n + 1) as f64 / rate);
        out.push(BaseAccel::REST);
        BaseSignal { times, values: out }
    }

    /// A half-sine shock pulse of `peak` (m/s²) lasting `duration` (s) along the unit direction
    /// `dir`, starting at `start`: `SHOCK_SEGMENTS` linear pieces, whose largest departure from
    /// the sine is 1 - cos(pi / 2 / SHOCK_SEGMENTS), 0.03 % of the peak.
    pub fn half_sine(peak: f64, duration: f64, dir: BaseAccel, start: f64) -> BaseSignal {
        let n = SHOCK_SEGMENTS;
        let times = (0..=n)
            .map(|i| start + duration * i as f64 / n as f64)
            .collect();
        let values = (0..=n)
            .map(|i| {
                let v = peak * (std::f64::consts::PI * i as f64 / n as f64).sin();
                BaseAccel {
                    ax: v * dir.ax,
                    ay: v * dir.ay,
                }
            })
            .collect::<Vec<_>>();
        let mut values = values;
        // the ends are exactly zero (sin(pi) is not)
        values[0] = BaseAccel::REST;
        values[n] = BaseAccel::REST;
        BaseSignal { times, values }
    }

    /// The acceleration at `t`.
    pub fn at(&self, t: f64) -> BaseAccel {
        let (ts, vs) = (&self.times, &self.values);
        if t <= ts[0] {
            return vs[0];
        }
        let i = ts.partition_point(|&x| x <= t);
        if i == ts.len() {
            return vs[ts.len() - 1];
        }
        let (t0, t1) = (ts[i - 1], ts[i]);
        let w = (t - t0) / (t1 - t0);
        BaseAccel {
            ax: vs[i - 1].ax + w * (vs[i].ax - vs[i - 1].ax),
            ay: vs[i - 1].ay + w * (vs[i].ay - vs[i - 1].ay),
        }
    }

    /// The last sample's time.
    pub fn end(&self) -> f64 {
        self.times[self.times.len() - 1]
    }

    /// The sample times and values.
    pub fn samples(&self) -> impl Iterator<Item = (f64, BaseAccel)> + '_ {
        self.times.iter().copied().zip(self.values.iter().copied())
    }

    /// The same signal `dt` later.
    pub fn delayed(&self, dt: f64) -> BaseSignal {
        BaseSignal {
            times: self.times.iter().map(|t| t + dt).collect(),
            values: self.values.clone(),
        }
    }
}

/// Linear pieces of a half-sine shock pulse.
pub const SHOCK_SEGMENTS: usize = 64;

/// Longest half-sine shock pulse (s): at 10 s a pulse is a slow, quasi-static load.
pub const MAX_SHOCK_DURATION: f64 = 10.0;

/// Advance `m` to `t_end` under `signal`: the acceleration now is applied, then each piece
/// between two samples is a linear ramp ([`ShiftRobot::advance_ramped`]), so that every sample
/// time is a step boundary. `sample` as in [`ShiftRobot::advance_sampled`], and also just after
/// each event where `at_events` ([`ShiftRobot::advance_ramped_watching_events`]).
pub fn drive<F: FnMut(&super::Outputs)>(
    m: &mut ShiftRobot,
    signal: &BaseSignal,
    t_end: f64,
    dt: f64,
    at_events: bool,
    mut sample: F,
) -> Result<(), ModelError> {
    let now = m.time();
    let a = signal.at(now);
    if m.state().applied.base != a {
        m.set_inputs(Inputs {
            base: a,
            ..m.state().applied
        })?;
    }
    let first = signal.times.partition_point(|&t| t <= now);
    let mut piece = |m: &mut ShiftRobot, tb: f64| {
        if at_events {
            m.advance_ramped_watching_events(tb, signal.at(tb), dt, &mut sample)
        } else {
            m.advance_ramped(tb, signal.at(tb), dt, &mut sample)
        }
    };
    for &tb in signal.times[first..].iter().take_while(|&&t| t < t_end) {
        piece(m, tb)?;
    }
    piece(m, t_end)
}

/// An acceleration power spectral density: (frequency in Hz, density in (m/s²)²/Hz), straight
/// lines between its points on log-log axes, as vibration test profiles are given.
#[derive(Clone, Debug, PartialEq)]
pub struct Psd {
    points: Vec<(f64, f64)>,
}

/// The columns of a PSD table (CSV).
pub const PSD_COLUMNS: [&str; 2] = ["frequency_hz", "psd_m2_s4_per_hz"];

impl Psd {
    /// A profile from its breakpoints: two or more, frequencies finite, positive and
    /// increasing, densities finite and positive.
    pub fn new(points: Vec<(f64, f64)>) -> Result<Psd, String> {
        if points.len() < 2 {
            return Err(format!(
                "a PSD needs two or more points, it has {}",
                points.len()
            ));
        }
        for (i, &(f, s)) in points.iter().enumerate() {
            if !(f.is_finite() && f > 0.0) || (i > 0 && f <= points[i - 1].0) {
                return Err(format!(
                    "PSD point {i}: frequency {f} Hz is not positive or not above the one before"
                ));
            }
            if !(s.is_finite() && s > 0.0) {
                return Err(format!(
                    "PSD point {i}: density {s} (m/s2)2/Hz at {f} Hz is not positive"
                ));
            }
        }
        Ok(Psd { points })
    }

    /// ISO 16750-3, random vibration test IV: passenger car, sprung masses (vehicle body).
    /// 10 to 1000 Hz, r.m.s. acceleration 27.8 m/s².
    pub fn iso_16750_3_vehicle_body() -> Psd {
        Psd {
            points: vec![
                (10.0, 20.0),
                (55.0, 6.5),
                (180.0, 0.25),
                (300.0, 0.25),
                (360.0, 0.14),
                (1000.0, 0.14),
            ],
        }
    }

    /// A profile from a CSV `frequency_hz,psd_m2_s4_per_hz`; errors name `file` and the line.
    pub fn parse_csv(text: &str, file: &str) -> Result<Psd, String> {
        let rows = crate::csv_file::read(text, file, &PSD_COLUMNS)?;
        for (line, v) in &rows {
            if v[1] <= 0.0 {
                return Err(format!(
                    "{file}:{line}: psd_m2_s4_per_hz = {} is not positive",
                    v[1]
                ));
            }
        }
        crate::csv_file::increasing(&rows, file, (0, "frequency_hz"), "above")?;
        Psd::new(rows.iter().map(|r| (r.1[0], r.1[1])).collect())
            .map_err(|e| format!("{file}: {e}"))
    }

    /// The profile's band (Hz).
    pub fn band(&self) -> (f64, f64) {
        (self.points[0].0, self.points[self.points.len() - 1].0)
    }

    /// The density at `f` ((m/s²)²/Hz): log-log interpolation, zero outside the band.
    pub fn density(&self, f: f64) -> f64 {
        let (lo, hi) = self.band();
        if !(lo..=hi).contains(&f) {
            return 0.0;
        }
        let i = self
            .points
            .partition_point(|p| p.0 <= f)
            .clamp(1, self.points.len() - 1);
        let ((f0, s0), (f1, s1)) = (self.points[i - 1], self.points[i]);
        let slope = (s1 / s0).ln() / (f1 / f0).ln();
        s0 * (f / f0).powf(slope)
    }

    /// The r.m.s. acceleration (m/s²): the square root of the profile's exact integral.
    pub fn rms(&self) -> f64 {
        let power: f64 = self
            .points
            .windows(2)
            .map(|w| {
                let ((f0, s0), (f1, s1)) = (w[0], w[1]);
                let b = (s1 / s0).ln() / (f1 / f0).ln();
                if (b + 1.0).abs() < 1e-12 {
                    s0 * f0 * (f1 / f0).ln()
                } else {
                    s0 * f0 / (b + 1.0) * ((f1 / f0).powf(b + 1.0) - 1.0)
                }
            })
            .sum();
        power.sqrt()
    }

    /// A random acceleration (m/s²) of `duration` s sampled at `rate` Hz with this density:
    /// a sum of cosines on the record's frequency grid (spacing 1 / duration) across the band,
    /// each of amplitude sqrt(2 S(f) df) and a uniform random phase drawn from `seed`,
    /// evaluated by an inverse FFT. The same seed gives the same signal on every machine.
    pub fn synthesize(&self, duration: f64, rate: f64, seed: u64) -> Result<Vec<f64>, String> {
        let (lo, hi) = self.band();
        if !(duration.is_finite() && duration > 0.0) {
            return Err(format!(
                "the vibration's duration {duration} s is not positive"
            ));
        }
        if !(rate.is_finite() && rate > 2.0 * hi) {
            return Err(format!(
                "the sample rate {rate} Hz must exceed twice the profile's top frequency, {hi} Hz"
            ));
        }
        let n = (duration * rate).round() as usize;
        if n > 1 << 27 {
            return Err(format!(
                "{n} samples ({duration} s at {rate} Hz) are too many: at most 2^27"
            ));
        }
        let df = rate / n as f64;
        if df > lo {
            return Err(format!(
                "a duration of {duration} s resolves {df} Hz, coarser than the profile's lowest frequency {lo} Hz: make it longer"
            ));
        }
        use rustfft::num_complex::Complex;
        let mut random = Random::new(seed);
        let mut spectrum = vec![Complex::new(0.0, 0.0); n];
        for (k, bin) in spectrum.iter_mut().enumerate().take(n.div_ceil(2)).skip(1) {
            let f = k as f64 * df;
            let phase = std::f64::consts::TAU * random.uniform();
            let s = self.density(f);
            if s > 0.0 {
                *bin = Complex::from_polar((2.0 * s * df).sqrt(), phase);
            }
        }
        rustfft::FftPlanner::new()
            .plan_fft_inverse(n)
            .process(&mut spectrum);
        let series: Vec<f64> = spectrum.iter().map(|c| c.re).collect();
        // the model's input range (the FMU's base_ax and base_ay)
        let peak = series.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        if peak > MAX_BASE_ACCELERATION {
            return Err(format!(
                "the vibration of {:.1} m/s2 rms reaches {peak:.1} m/s2 (seed {seed}), beyond {MAX_BASE_ACCELERATION} m/s2 (1000 g), the base acceleration the model takes",
                self.rms()
            ));
        }
        Ok(series)
    }
}

/// The unit direction in the lever plane named `+x`, `-x`, `+y` or `-y`, or given as an angle
/// in degrees from +X toward +Y.
pub fn direction(text: &str) -> Result<BaseAccel, String> {
    let unit = |deg: f64| BaseAccel {
        ax: (deg * DEG).cos(),
        ay: (deg * DEG).sin(),
    };
    Ok(match text.trim() {
        "+x" | "x" => BaseAccel { ax: 1.0, ay: 0.0 },
        "-x" => BaseAccel { ax: -1.0, ay: 0.0 },
        "+y" | "y" => BaseAccel { ax: 0.0, ay: 1.0 },
        "-y" => BaseAccel { ax: 0.0, ay: -1.0 },
        t => match t.parse::<f64>() {
            Ok(deg) if deg.is_finite() => unit(deg),
            _ => {
                return Err(format!(
                    "direction `{t}`: give +x, -x, +y, -y or an angle in degrees from +X toward +Y"
                ))
            }
        },
    })
}

/// What a load did to the lever resting in one gear.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LoadOutcome {
    pub gear: String,
    pub robot_attached: bool,
    /// The lever never left its gear's basin (no crest crossed) and ended in it.
    pub held: bool,
    pub final_gear: String,
    /// Where it came to rest (deg).
    pub final_angle_deg: f64,
    /// The largest distance of the lever from the gear's notch during the load (deg).
    pub excursion_deg: f64,
    /// At rest again at the end.
    pub settled: bool,
    pub end_stop_hits: u32,
    pub lock_hits: u32,
}

/// The interval (s) at which the load test watches the lever's angle for its excursion and a
/// crest crossed.
pub const WATCH_INTERVAL: f64 = 1e-4;

/// Longest time after a load for the lever to come to rest (s): a lever that has not settled
/// 100 s after the load will not.
pub const MAX_SETTLE_AFTER: f64 = 100.0;

/// Apply `signal` (its time 0 at the moment the lever rests) to the lever resting in `gear`
/// (index into the plate's gears): it starts at the notch, comes to rest there under gravity
/// at rest, then the load runs and `after` more seconds follow for it to settle.
pub fn load_test(
    cfg: &Config,
    detent: Arc<Detent>,
    gear: usize,
    signal: &BaseSignal,
    after: f64,
) -> Result<LoadOutcome, ModelError> {
    let notch = detent.gears[gear].notch;
    let cfg = Config {
        phi0: notch,
        limit_block_enabled: false,
        ..cfg.clone()
    };
    let mut m = ShiftRobot::new(cfg.clone(), detent.clone(), Inputs::default())?;
    // rest first: a lever alone sinks from the notch until friction holds it
    while !m.state().settled && m.time() < 5.0 {
        m.advance_to_event(5.0)?;
    }
    let t0 = m.time();
    let signal = signal.delayed(t0);
    let crests = &detent.crests;
    let basin = |q: f64| detent.gear_index(q);
    let mut excursion: f64 = (m.state().q - notch).abs();
    let mut left = basin(m.state().q) != gear;
    let watch = |o: &super::Outputs| {
        excursion = excursion.max((o.phi1 - notch).abs());
        left |= basin(o.phi1) != gear;
    };
    drive(
        &mut m,
        &signal,
        signal.end() + after,
        WATCH_INTERVAL,
        true,
        watch,
    )?;
    let s = *m.state();
    excursion = excursion.max((s.q - notch).abs());
    let final_gear = basin(s.q);
    let name = |i: usize| {
        detent
            .gears
            .get(i)
            .map(|g| g.name.clone())
            .unwrap_or_else(|| format!("past {}", crests.len()))
    };
    Ok(LoadOutcome {
        gear: name(gear),
        robot_attached: cfg.robot_attached,
        held: !left && final_gear == gear,
        final_gear: name(final_gear),
        final_angle_deg: s.q / DEG,
        excursion_deg: excursion / DEG,
        settled: s.settled,
        end_stop_hits: s.end_hits,
        lock_hits: s.lock_hits,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_iso_16750_3_vehicle_body_profile_has_the_standards_rms_of_27_8() {
        let psd = Psd::iso_16750_3_vehicle_body();
        assert!((psd.rms() - 27.8).abs() < 0.05, "{}", psd.rms());
        assert_eq!(psd.density(10.0), 20.0);
        assert!((psd.density(55.0) - 6.5).abs() < 1e-12);
        assert_eq!(psd.density(5.0), 0.0);
    }

    #[test]
    fn a_synthesized_vibration_has_the_profiles_rms_and_is_reproducible() {
        let psd = Psd::iso_16750_3_vehicle_body();
        let x = psd.synthesize(4.0, 4096.0, 7).unwrap();
        assert_eq!(x.len(), 16384);
        let rms = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
        assert!((rms / psd.rms() - 1.0).abs() < 0.01, "{rms}");
        assert_eq!(x, psd.synthesize(4.0, 4096.0, 7).unwrap());
        assert_ne!(x, psd.synthesize(4.0, 4096.0, 8).unwrap());
    }

    #[test]
    fn bad_profiles_and_records_are_refused_with_the_file_and_line() {
        assert!(Psd::new(vec![(10.0, 1.0), (20.0, 0.0)])
            .unwrap_err()
            .contains("not positive"));
        assert!(Psd::new(vec![(10.0, 1.0)]).is_err());
        let e =
            Psd::parse_csv("frequency_hz,psd_m2_s4_per_hz\n10,1\n20,-1\n", "p.csv").unwrap_err();
        assert!(e.starts_with("p.csv:3:"), "{e}");
        let e = BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n", "a.csv").unwrap_err();
        assert!(e.contains("no samples"), "{e}");
        let e =
            BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n0,1,2\n0,1,2\n", "a.csv").unwrap_err();
        assert!(e.starts_with("a.csv:3:"), "{e}");
        let e = BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n0,nan,2\n", "a.csv").unwrap_err();
        assert!(e.starts_with("a.csv:2:"), "{e}");
        let too_fast = Psd::iso_16750_3_vehicle_body().synthesize(1.0, 1500.0, 1);
        assert!(too_fast.unwrap_err().contains("twice"));
    }

    #[test]
    fn a_base_acceleration_beyond_what_the_model_takes_is_refused_as_the_fmus_input_is() {
        // the FMU's base_ax and base_ay take [-1e4, 1e4] m/s2: a record or a synthesized
        // vibration beyond it is refused before it runs, with the line of the sample
        let at_limit = format!("time_s,ax_mps2,ay_mps2\n0,0,0\n0.01,0,-{MAX_BASE_ACCELERATION}\n");
        assert!(BaseSignal::parse_csv(&at_limit, "a.csv").is_ok());
        let e = BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n0,0,0\n0.01,50000,0\n", "a.csv")
            .unwrap_err();
        assert!(
            e.starts_with("a.csv:3: ax_mps2 = 50000 is beyond 10000 m/s2"),
            "{e}"
        );
        let e = BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n0,0,-1e4\n0.01,0,-1.5e4\n", "a.csv")
            .unwrap_err();
        assert!(e.starts_with("a.csv:3: ay_mps2 = -15000 is beyond"), "{e}");
        // about 10^4 m/s2 rms: its peaks reach several times that
        let loud = Psd::new(vec![(10.0, 1e5), (1000.0, 1e5)]).unwrap();
        let e = loud.synthesize(1.0, 4096.0, 1).unwrap_err();
        assert!(e.contains("beyond 10000 m/s2"), "{e}");
        let default = Psd::iso_16750_3_vehicle_body()
            .synthesize(5.0, 8192.0, 1)
            .unwrap();
        assert!(default.iter().all(|v| v.abs() <= MAX_BASE_ACCELERATION));
    }

    #[test]
    fn a_signal_interpolates_linearly_and_holds_its_ends() {
        let s = BaseSignal::parse_csv("time_s,ax_mps2,ay_mps2\n0,0,0\n1,2,-4\n", "a.csv").unwrap();
        assert_eq!(s.at(0.5), BaseAccel { ax: 1.0, ay: -2.0 });
        assert_eq!(s.at(-1.0), BaseAccel::REST);
        assert_eq!(s.at(3.0), BaseAccel { ax: 2.0, ay: -4.0 });
        let pulse = BaseSignal::half_sine(500.0, 0.006, direction("-x").unwrap(), 0.0);
        assert!((pulse.at(0.003).ax + 500.0).abs() < 1e-9);
        assert_eq!(pulse.at(0.006), BaseAccel::REST);
        assert!((pulse.at(0.0015).ax + 500.0 * (0.25 * std::f64::consts::PI).sin()).abs() < 0.2);
    }
}
