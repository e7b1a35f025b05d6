//! Measured plates for the tests: the shipped profile with seeded Gaussian noise on y.
#![allow(dead_code)]

use shift_robot::physics::default_resources_dir;
use shift_robot::random::Random;

/// The shipped profile's CSV text.
pub fn shipped_text() -> String {
    std::fs::read_to_string(default_resources_dir().join("detent_profile.csv")).unwrap()
}

/// The shipped profile's CSV with Gaussian noise of `sigma` (m) on y, the points' x kept.
pub fn noisy_profile_text(sigma: f64, seed: u64) -> String {
    let mut rng = Random::new(seed);
    let mut out = String::from("x_mm,y_mm\n");
    for line in shipped_text().lines().skip(1) {
        let (x, y) = line.split_once(',').unwrap();
        let y: f64 = y.parse().unwrap();
        out += &format!("{x},{:.6}\n", y + sigma * 1e3 * rng.normal());
    }
    out
}

/// The shipped profile scaled about the lever pivot by `factor`: the same notches, at `factor`
/// times the radius (a plate of another shifter).
pub fn scaled_profile_text(factor: f64) -> String {
    let mut out = String::from("x_mm,y_mm\n");
    for line in shipped_text().lines().skip(1) {
        let (x, y) = line.split_once(',').unwrap();
        let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
        out += &format!("{:.6},{:.6}\n", factor * x, factor * y);
    }
    out
}
