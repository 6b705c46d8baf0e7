//! `airspring init`: a commented default config.

use airspring::io::config::{default_config, to_commented_toml};

use crate::cli::InitArgs;
use crate::input::bad;
use crate::output::{self, Files};

pub fn run(a: &InitArgs) -> anyhow::Result<()> {
    let text = to_commented_toml(&default_config()) + &corner_tables_doc();
    match &a.file {
        None => output::stdout(|w| w.write_all(text.as_bytes())),
        Some(path) => {
            // A dangling symbolic link exists too: writing would create its target.
            if std::fs::symlink_metadata(path).is_ok() && !a.force {
                return Err(bad(format!(
                    "{} exists; pass --force to overwrite it",
                    path.display()
                )));
            }
            let out = Files::new().output("FILE", path)?;
            out.write("TOML config", |w| w.write_all(text.as_bytes()))
        }
    }
}

/// The `[corner.*]` tables, commented out: they have no default (every corner is
/// the top level until one is given).
fn corner_tables_doc() -> String {
    use airspring::params::corner::{CORNER_TABLES, CORNER_VEHICLE_KEYS};
    format!(
        "\n# The corners of a half or full car (vehicle.kind; MODEL.md \"Vehicle\"): the\n\
         # top-level tables above are every corner's; [corner.front.<table>] and\n\
         # [corner.rear.<table>] override them per axle, [corner.front_left.<table>] (and\n\
         # front_right, rear_left, rear_right) per corner; a half-pitch car's corners are\n\
         # front and rear, a half-roll car's left and right. A corner beats its axle, which\n\
         # beats the top level. <table> is any of {}, or [vehicle] with {} only:\n\
         # the run, solver, terrain, body and anti-roll bars are the vehicle's.\n\
         # [corner.rear.air_spring]\n\
         # accumulator_volume_m3 = 0.003\n",
        CORNER_TABLES.join(", "),
        CORNER_VEHICLE_KEYS.join(", ")
    )
}
