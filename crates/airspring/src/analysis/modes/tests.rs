//! Against hand-written mass, stiffness and damping matrices (MODEL.md "Modal
//! analysis"): coordinates q = (z, θ, φ, wheels), a corner at (x, y) has body height
//! z − x θ + y φ; its spring k (damper c) acts on z − x θ + y φ − w, its tire k_t on
//! w; an axle's bar k_φ on the relative roll ((z_L − w_L) − (z_R − w_R))/t.
use nalgebra::{DMatrix, SymmetricEigen};

use super::*;
use crate::params::VehicleKind;

struct Car {
    kind: VehicleKind,
    body: BodyParams,
    /// Per corner (in `kind.corners()` order): spring k, damper c, tire k_t, wheel mass.
    corners: Vec<(f64, f64, f64, f64)>,
    bars_n_m_rad: (f64, f64),
}

impl Car {
    /// The body coordinates the kind has, then its wheels.
    fn coordinates(&self) -> Vec<Coordinate> {
        let mut q = vec![Coordinate::Heave];
        if matches!(self.kind, VehicleKind::HalfPitch | VehicleKind::Full) {
            q.push(Coordinate::Pitch);
        }
        if matches!(self.kind, VehicleKind::HalfRoll | VehicleKind::Full) {
            q.push(Coordinate::Roll);
        }
        q.extend(self.kind.corners().iter().map(|&c| Coordinate::Wheel(c)));
        q
    }

    fn xy(&self, c: CornerPosition) -> (f64, f64) {
        let layout = crate::params::VehicleLayout::uniform(
            self.kind,
            self.body,
            &crate::params::Parameters::thesis(),
        );
        layout.corner_xy_m(c)
    }

    /// M, K, C.
    fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let q = self.coordinates();
        let n = q.len();
        let at = |c: Coordinate| q.iter().position(|k| *k == c);
        let mut m = DMatrix::zeros(n, n);
        let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        m[(0, 0)] = self.body.mass_kg;
        if let Some(i) = at(Coordinate::Pitch) {
            m[(i, i)] = self.body.pitch_inertia_kg_m2;
        }
        if let Some(i) = at(Coordinate::Roll) {
            m[(i, i)] = self.body.roll_inertia_kg_m2;
        }
        // The gradient of a corner's spring deflection over q.
        let deflection = |pos: CornerPosition| {
            let (x, y) = self.xy(pos);
            let mut g = DVector::zeros(n);
            g[0] = 1.0;
            if let Some(i) = at(Coordinate::Pitch) {
                g[i] = -x;
            }
            if let Some(i) = at(Coordinate::Roll) {
                g[i] = y;
            }
            g[at(Coordinate::Wheel(pos)).unwrap()] = -1.0;
            g
        };
        for (&pos, &(ks, cs, kt, mw)) in self.kind.corners().iter().zip(&self.corners) {
            let g = deflection(pos);
            k += &g * g.transpose() * ks;
            c += &g * g.transpose() * cs;
            let w = at(Coordinate::Wheel(pos)).unwrap();
            k[(w, w)] += kt;
            m[(w, w)] = mw;
        }
        for (left, right, t, bar) in [
            (
                CornerPosition::FrontLeft,
                CornerPosition::FrontRight,
                self.body.track_front_m,
                self.bars_n_m_rad.0,
            ),
            (
                CornerPosition::RearLeft,
                CornerPosition::RearRight,
                self.body.track_rear_m,
                self.bars_n_m_rad.1,
            ),
            (
                CornerPosition::Left,
                CornerPosition::Right,
                self.body.track_front_m,
                self.bars_n_m_rad.0,
            ),
        ] {
            if at(Coordinate::Wheel(left)).is_none() || bar == 0.0 {
                continue;
            }
            let g = (deflection(left) - deflection(right)) / t;
            k += &g * g.transpose() * bar;
        }
        (m, k, c)
    }

    /// ẋ = A x with x = (q, q̇).
    fn state_matrix(&self, damped: bool) -> (DMatrix<f64>, Vec<(Coordinate, usize)>) {
        let (m, k, c) = self.matrices();
        let n = m.nrows();
        let m_inv = m.try_inverse().unwrap();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n))
            .copy_from(&DMatrix::identity(n, n));
        a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * k));
        if damped {
            a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * c));
        }
        let slots = self.coordinates().into_iter().zip(0..n).collect();
        (a, slots)
    }

    /// The undamped frequencies (Hz) of K φ = ω² M φ through M^{-1/2} K M^{-1/2}.
    fn undamped_hz(&self) -> Vec<f64> {
        let (m, k, _) = self.matrices();
        let s = m.map_diagonal(|x| 1.0 / x.sqrt());
        let s = DMatrix::from_diagonal(&s);
        let e = SymmetricEigen::new(&s * k * &s);
        let mut f: Vec<f64> = e.eigenvalues.iter().map(|w2| w2.sqrt() / TAU).collect();
        f.sort_by(f64::total_cmp);
        f
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

/// The quarter car's two frequencies (Hz): det([k, −k; −k, k + k_t] − ω² diag(m_s, m_t)) = 0,
/// ω² = (P ∓ √(P² − 4 k k_t/(m_s m_t)))/2 with P = k/m_s + (k + k_t)/m_t.
fn quarter_car_hz(k: f64, kt: f64, ms: f64, mt: f64) -> (f64, f64) {
    let p = k / ms + (k + kt) / mt;
    let d = (p * p - 4.0 * k * kt / (ms * mt)).sqrt();
    (((p - d) / 2.0).sqrt() / TAU, ((p + d) / 2.0).sqrt() / TAU)
}

fn coupled_full_car() -> Car {
    Car {
        kind: VehicleKind::Full,
        body: BodyParams {
            mass_kg: 1200.0,
            pitch_inertia_kg_m2: 1800.0,
            roll_inertia_kg_m2: 450.0,
            cg_to_front_axle_m: 1.1,
            cg_to_rear_axle_m: 1.6,
            track_front_m: 1.55,
            track_rear_m: 1.5,
            cg_height_m: 0.5,
        },
        corners: vec![
            (25e3, 1500.0, 200e3, 40.0),
            (25e3, 1500.0, 200e3, 40.0),
            (30e3, 1800.0, 220e3, 50.0),
            (30e3, 1800.0, 220e3, 50.0),
        ],
        bars_n_m_rad: (15e3, 5e3),
    }
}

#[test]
fn a_coupled_full_cars_modes_are_the_matrices_eigenproblems_and_named() {
    let car = coupled_full_car();
    let (a, slots) = car.state_matrix(false);
    let modes = modes(&a, &slots, &car.body).unwrap();
    let expected = car.undamped_hz();
    assert_eq!(modes.len(), 7, "{modes:#?}");
    for (m, f) in modes.iter().zip(&expected) {
        assert!(
            close(m.frequency_hz, *f, 1e-9),
            "{} Hz against {f}",
            m.frequency_hz
        );
        assert!(m.damping_ratio.abs() < 1e-9, "{m:?}");
    }
    let mut names: Vec<&str> = modes.iter().map(|m| m.name.as_str()).collect();
    // Body modes below wheel modes.
    names[..3].sort_unstable();
    assert_eq!(&names[..3], ["bounce", "pitch", "roll"], "{modes:#?}");
    let mut wheels = names[3..].to_vec();
    wheels.sort_unstable();
    assert_eq!(
        wheels,
        [
            "front wheel hop",
            "front wheel tramp",
            "rear wheel hop",
            "rear wheel tramp"
        ],
        "{modes:#?}"
    );
    // Shapes: normalised, real, on the coordinates in order.
    for m in &modes {
        assert_eq!(m.shape.len(), 7);
        assert!(m.shape.iter().all(|(_, x)| x.is_finite()));
    }
    let roll = modes.iter().find(|m| m.name == "roll").unwrap();
    assert_eq!(roll.shape[2].0, Coordinate::Roll);
    assert!(roll.shape[2].1 > 0.0);
}

#[test]
fn damping_gives_the_ratio_of_the_eigenvalue_and_lowers_the_frequency() {
    let car = coupled_full_car();
    let (a, slots) = car.state_matrix(true);
    let damped = modes(&a, &slots, &car.body).unwrap();
    let undamped = car.undamped_hz();
    assert_eq!(damped.len(), 7);
    for m in &damped {
        assert!(m.damping_ratio > 0.0 && m.damping_ratio < 1.0, "{m:?}");
    }
    // Light damping moves each |λ| little: the modes still pair up with the
    // undamped ones within the damping's order.
    for (m, f) in damped.iter().zip(&undamped) {
        assert!(close(m.frequency_hz, *f, 0.2), "{m:?} against {f}");
    }
}

#[test]
fn a_decoupled_full_car_is_three_quarter_cars_and_a_warp() {
    // I_θ = M a b, I_φ = M (t/2)², four identical corners, a = b, no bars: every
    // corner carries M/4 and sees the others not at all. Bounce, pitch and roll are
    // each the quarter car (M/4, m_t on k, k_t); the warp pattern of the wheels
    // leaves the body still: ω² = (k + k_t)/m_t.
    let (ms, mt, k, kt) = (270.0, 15.0, 20e3, 150e3);
    let body = BodyParams::of_corner_mass(ms);
    let car = Car {
        kind: VehicleKind::Full,
        body,
        corners: vec![(k, 0.0, kt, mt); 4],
        bars_n_m_rad: (0.0, 0.0),
    };
    let (a, slots) = car.state_matrix(false);
    let found: Vec<f64> = modes(&a, &slots, &body)
        .unwrap()
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    let (low, high) = quarter_car_hz(k, kt, ms, mt);
    let warp = ((k + kt) / mt).sqrt() / TAU;
    let mut closed = vec![low, low, low, high, high, high, warp];
    closed.sort_by(f64::total_cmp);
    assert_eq!(found.len(), 7);
    for (f, c) in found.iter().zip(&closed) {
        assert!(close(*f, *c, 1e-8), "{found:?} against {closed:?}");
    }
}

/// `modes` of the undamped car, checked against its eigenproblem to 1e-9.
fn undamped_modes_match_the_eigenproblem(car: &Car) -> Vec<Mode> {
    let (a, slots) = car.state_matrix(false);
    let modes = modes(&a, &slots, &car.body).unwrap();
    let expected = car.undamped_hz();
    assert_eq!(modes.len(), expected.len());
    for (m, f) in modes.iter().zip(&expected) {
        assert!(close(m.frequency_hz, *f, 1e-9), "{m:?} against {f}");
    }
    modes
}

#[test]
fn a_half_pitch_car_has_bounce_pitch_and_two_wheel_hops() {
    let full = coupled_full_car();
    let car = Car {
        kind: VehicleKind::HalfPitch,
        body: BodyParams {
            mass_kg: 600.0,
            pitch_inertia_kg_m2: 900.0,
            ..full.body
        },
        corners: vec![(50e3, 0.0, 400e3, 80.0), (60e3, 0.0, 440e3, 100.0)],
        bars_n_m_rad: (0.0, 0.0),
    };
    let modes = undamped_modes_match_the_eigenproblem(&car);
    let mut body: Vec<&str> = modes[..2].iter().map(|m| m.name.as_str()).collect();
    body.sort_unstable();
    assert_eq!(body, ["bounce", "pitch"], "{modes:#?}");
    let mut wheels: Vec<&str> = modes[2..].iter().map(|m| m.name.as_str()).collect();
    wheels.sort_unstable();
    assert_eq!(wheels, ["front wheel hop", "rear wheel hop"], "{modes:#?}");
}

#[test]
fn a_half_roll_car_has_bounce_roll_and_wheel_hop_and_tramp() {
    let full = coupled_full_car();
    let car = Car {
        kind: VehicleKind::HalfRoll,
        body: BodyParams {
            mass_kg: 600.0,
            roll_inertia_kg_m2: 250.0,
            ..full.body
        },
        corners: vec![(50e3, 0.0, 400e3, 80.0), (50e3, 0.0, 400e3, 80.0)],
        bars_n_m_rad: (20e3, 0.0),
    };
    let modes = undamped_modes_match_the_eigenproblem(&car);
    let names: Vec<&str> = modes.iter().map(|m| m.name.as_str()).collect();
    assert!(
        names.contains(&"bounce") && names.contains(&"roll"),
        "{names:?}"
    );
    assert!(
        names.contains(&"wheel hop") && names.contains(&"wheel tramp"),
        "{names:?}"
    );
}

#[test]
fn real_eigenvalues_are_no_modes_and_bad_input_is_refused() {
    // One overdamped corner on a rigid base: ẍ = −k x − c ẋ with c² > 4k.
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, -5.0]);
    let slots = [(Coordinate::Heave, 0)];
    assert!(modes(&a, &slots, &BodyParams::default())
        .unwrap()
        .is_empty());
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]);
    let m = modes(&a, &slots, &BodyParams::default()).unwrap();
    assert_eq!(m.len(), 1);
    assert!(close(m[0].frequency_hz, 2.0 / TAU, 1e-12));
    assert!(close(m[0].damping_ratio, 0.1, 1e-12));
    assert_eq!(m[0].name, "bounce");
    assert_eq!(m[0].shape, vec![(Coordinate::Heave, 1.0)]);
    let bad = DMatrix::from_row_slice(2, 2, &[0.0, f64::NAN, -4.0, -0.4]);
    assert!(matches!(
        modes(&bad, &slots, &BodyParams::default()),
        Err(ModesError::BadMatrix { .. })
    ));
    assert!(matches!(
        modes(&a, &[(Coordinate::Heave, 2)], &BodyParams::default()),
        Err(ModesError::BadSlot { .. })
    ));
}

#[test]
fn the_mode_table_has_a_row_a_mode() {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]);
    let m = modes(&a, &[(Coordinate::Heave, 0)], &BodyParams::default()).unwrap();
    let t = mode_table(&m);
    assert_eq!(t.names(), ["name", "frequency_hz", "damping_ratio"]);
    assert_eq!(t.get(0, "name"), Some(&Cell::Text("bounce".into())));
    assert_eq!(t.number(0, "damping_ratio"), Some(m[0].damping_ratio));
}
