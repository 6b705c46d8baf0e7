//! Development aid: which literal variants reproduce the golden closed run.
use airspring::integrators::{PcCoefficients, ThesisIntegrator, THESIS_COEFFICIENTS};
use airspring::io::thesis_input;
use airspring::run::{stagewise_system, FixedStepRun, NoRecording};

fn main() {
    let text =
        std::fs::read_to_string("../shared/data/golden/thesis-closed-omega4.input.dat").unwrap();
    let p = thesis_input::parse(&text).unwrap().to_parameters();
    let base = THESIS_COEFFICIENTS;
    // MODEL.md quotes the corrector's third weight as 0.20833333; the listing has .20833330d0.
    let model_md = PcCoefficients {
        corrector_f: [0.375, 0.79166667, -0.20833333, 0.041666667],
        ..base
    };
    let listing_corr = PcCoefficients {
        corrector_f: [0.375, 0.79166667, -0.2083333, 0.041666667],
        ..base
    };
    let listing_gill = PcCoefficients {
        gill_a: [0.5, 0.29289322, 1.7071068, 0.16666667],
        gill_b: [1.0, 0.29289322, 1.7071068, 0.33333333],
        gill_c: [0.5, 0.29289322, 1.7071068, 0.5],
        ..base
    };
    let both = PcCoefficients {
        corrector_f: listing_corr.corrector_f,
        ..listing_gill
    };
    let exact_am = PcCoefficients {
        corrector_f: [9.0 / 24.0, 19.0 / 24.0, -5.0 / 24.0, 1.0 / 24.0],
        ..base
    };
    for (name, c) in [
        ("thesis mode (listing)", base),
        ("model.md corrector", model_md),
        ("listing corrector", listing_corr),
        ("listing gill", listing_gill),
        ("both", both),
        ("exact AM4", exact_am),
    ] {
        let sim = FixedStepRun::start(
            &p,
            stagewise_system(&p).unwrap(),
            ThesisIntegrator::with_coefficients(p.run.step_s, c),
        )
        .unwrap();
        let r = sim.run(&mut NoRecording).unwrap();
        let t = r.measurement.unwrap_or_default().transmissibility;
        println!(
            "{name:20} T = {t:.15}  rel to gold {:+.2e}",
            t / 1.181785883513974 - 1.0
        );
    }
}
