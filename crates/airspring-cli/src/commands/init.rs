//! `airspring init`: a commented default config.

use airspring::io::config::{default_config, to_commented_toml};

use crate::cli::InitArgs;
use crate::input::bad;
use crate::output::{self, Files};

pub fn run(a: &InitArgs) -> anyhow::Result<()> {
    let text = to_commented_toml(&default_config());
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
