//! Levelling (issue 11 §2; MODEL.md "Levelling"): explore.
use airspring::params::{IntegratorKind, TerrainKind};
use airspring::run::{simulate, Sample};
use airspring::Parameters;

#[test]
fn explore() {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.terrain.kind = TerrainKind::Flat;
    p.run.duration_s = 20.0;
    p.vehicle.load_step_kg = 0.2 * p.vehicle.sprung_mass_kg;
    p.levelling.enabled = true;
    let mut rec: Vec<Sample> = Vec::new();
    let r = simulate(&p, &mut rec).unwrap();
    for s in rec.iter().step_by(25) {
        println!("{:.2} e={:.5} v={:?} f={:.3e} ps={:.4e}", s.t_s, s.state.deflection_m(), s.evaluation.levelling_valve, s.evaluation.levelling_flow_kg_s, s.evaluation.spring_pressure_pa);
    }
    println!("{:?} {:?}", r.air_ledger, r.events);
}
