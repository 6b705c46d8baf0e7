//! `airspring init`: a commented default config.

use airspring::io::config::{default_config, to_commented_toml};

use crate::cli::InitArgs;
use crate::input::bad;
use crate::output::write_atomic;

pub fn run(a: &InitArgs) -> anyhow::Result<()> {
    let text = to_commented_toml(&default_config());
    match &a.file {
        None => print!("{text}"),
        Some(path) => {
            if path.exists() && !a.force {
                return Err(bad(format!(
                    "{} exists; pass --force to overwrite it",
                    path.display()
                )));
            }
            super::check_output_path("FILE", path)?;
            write_atomic(path, |w| w.write_all(text.as_bytes()))?;
            eprintln!("wrote {}", path.display());
        }
    }
    Ok(())
}
