//! Progress of `batch` and `sweep` on stderr: a bar when stderr is a
//! terminal, nothing otherwise, so a script's or a job launcher's log holds
//! only what the command says on purpose (`tune` keeps its line per tenth).

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;

/// A bar over a count of episodes.
pub(crate) struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A bar for `total` episodes labelled `what` (`batch`, `sweep`), shown
    /// only on a terminal.
    pub fn new(what: &str, total: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            let template =
                format!("{what} {{bar:30}} {{pos}}/{{len}} episodes {{msg}} [{{elapsed_precise}}, {{eta}} left]");
            b.set_style(
                ProgressStyle::with_template(&template)
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        Progress { bar }
    }

    /// `n` more episodes are done.
    pub fn advance(&self, n: u64) {
        if let Some(b) = &self.bar {
            b.inc(n);
        }
    }

    /// A note beside the count (the sweep's point).
    pub fn note(&self, msg: String) {
        if let Some(b) = &self.bar {
            b.set_message(msg);
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
