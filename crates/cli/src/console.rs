//! What the command prints on standard error, and in which colours.
//!
//! Three kinds of lines: diagnostics (`error:`, `warning:`), always printed; progress (one
//! line per phase of a build), printed on a terminal or with `-v`; and the closing line that
//! says where the outputs were written, printed unless `-q`.
//!
//! **Invariant:** colour (ANSI escapes) is written only to a terminal and never when
//! `NO_COLOR` is set to a non-empty value or `TERM` is `dumb`; piped output is plain text.
//! clap colours its own help and usage errors by the same rules.

use std::io::IsTerminal;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use mdbook_symlab::{ProgressEvent, ProgressListener};

/// How much the command says, from `-q` and `-v`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verbosity {
    /// `-q`: diagnostics only.
    Quiet,
    /// Progress on a terminal (unless `SYMLAB_QUIET` is set), and the closing line.
    Normal,
    /// `-v`: progress even when piped, every chapter's status, and the closing line.
    Verbose,
}

/// Where the command's messages go and how they look.
#[derive(Debug, Clone, Copy)]
pub struct Console {
    /// The verbosity asked for.
    pub verbosity: Verbosity,
    /// Whether progress lines are printed.
    show_progress: bool,
    /// Whether standard error is a terminal (a ticking compile line needs one).
    terminal: bool,
    /// Whether lines get colour.
    colour: bool,
}

const BOLD_RED: &str = "\x1b[1;31m";
const BOLD_YELLOW: &str = "\x1b[1;33m";
const BOLD_GREEN: &str = "\x1b[1;32m";
const BOLD_CYAN: &str = "\x1b[1;36m";
const RESET: &str = "\x1b[0m";

/// Whether the environment allows colour on a terminal (`NO_COLOR`, `TERM=dumb`).
pub fn colour_allowed_by_environment() -> bool {
    let no_colour = std::env::var_os("NO_COLOR").is_some_and(|value| !value.is_empty());
    let dumb = std::env::var_os("TERM").is_some_and(|term| term == "dumb");
    !no_colour && !dumb
}

impl Console {
    /// A console for the flags given, looking at standard error and the environment.
    pub fn new(verbosity: Verbosity) -> Console {
        let terminal = std::io::stderr().is_terminal();
        let show_progress = match verbosity {
            Verbosity::Quiet => false,
            Verbosity::Normal => terminal && std::env::var_os("SYMLAB_QUIET").is_none(),
            Verbosity::Verbose => true,
        };
        Console {
            verbosity,
            show_progress,
            terminal,
            colour: terminal && colour_allowed_by_environment(),
        }
    }

    fn paint(&self, style: &str, text: &str) -> String {
        if self.colour {
            format!("{style}{text}{RESET}")
        } else {
            text.to_string()
        }
    }

    /// `error: …`, always.
    pub fn error(&self, message: &str) {
        eprintln!("{} {message}", self.paint(BOLD_RED, "error:"));
    }

    /// `  caused by: …` under an error.
    pub fn cause(&self, message: &str) {
        eprintln!("  {} {message}", self.paint(BOLD_RED, "caused by:"));
    }

    /// `warning: …`, always.
    pub fn warning(&self, message: &str) {
        eprintln!("{} {message}", self.paint(BOLD_YELLOW, "warning:"));
    }

    /// A progress line, on a terminal or with `-v`.
    pub fn progress(&self, message: &str) {
        if self.show_progress {
            eprintln!("{} {message}", self.paint(BOLD_CYAN, "symlab:"));
        }
    }

    /// A line only `-v` prints.
    pub fn detail(&self, message: &str) {
        if self.verbosity == Verbosity::Verbose {
            eprintln!("{message}");
        }
    }

    /// The closing line of a command, unless `-q`.
    pub fn finished(&self, message: &str) {
        if self.verbosity != Verbosity::Quiet {
            eprintln!("{} {message}", self.paint(BOLD_GREEN, "symlab:"));
        }
    }

    /// A progress listener for the preprocessor that prints one line per phase. While the
    /// chapter programs compile on a terminal, the line counts the seconds.
    pub fn progress_listener(self) -> ProgressListener {
        let ticker: Arc<Mutex<Option<Ticker>>> = Arc::new(Mutex::new(None));
        Box::new(move |event: &ProgressEvent| match event {
            ProgressEvent::Cached { chapters } => {
                self.progress(&format!(
                    "{} unchanged, outputs from the cache",
                    count(chapters.len(), "chapter")
                ));
            }
            ProgressEvent::Compiling { chapters } => {
                let line = format!(
                    "compiling {} ({})",
                    count(chapters.len(), "chapter program"),
                    chapters.join(", ")
                );
                if self.show_progress && self.terminal && self.verbosity == Verbosity::Normal {
                    if let Ok(mut ticker) = ticker.lock() {
                        *ticker = Some(Ticker::start(self, line));
                    }
                } else {
                    self.progress(&line);
                }
            }
            ProgressEvent::Compiled { seconds } => {
                // Dropping the ticker ends its line before the next one starts.
                if let Ok(mut ticker) = ticker.lock() {
                    drop(ticker.take());
                }
                self.progress(&format!("compiled in {seconds:.1} s"));
            }
            ProgressEvent::Running {
                chapter,
                number,
                total,
            } => self.progress(&format!("running chapter {number} of {total}: {chapter}")),
        })
    }
}

/// `1 chapter`, `3 chapters`.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// A progress line rewritten in place every second with the time so far; dropping it ends
/// the line.
struct Ticker {
    stop: std::sync::mpsc::Sender<()>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Ticker {
    fn start(console: Console, line: String) -> Ticker {
        let (stop, stopped) = std::sync::mpsc::channel::<()>();
        let thread = std::thread::spawn(move || {
            let started = Instant::now();
            let prefix = console.paint(BOLD_CYAN, "symlab:");
            loop {
                eprint!("\r{prefix} {line} {} s\x1b[K", started.elapsed().as_secs());
                if stopped.recv_timeout(Duration::from_secs(1))
                    != Err(std::sync::mpsc::RecvTimeoutError::Timeout)
                {
                    break;
                }
            }
            eprint!("\r{prefix} {line}\x1b[K\n");
        });
        Ticker {
            stop,
            thread: Some(thread),
        }
    }
}

impl Drop for Ticker {
    fn drop(&mut self) {
        let _ = self.stop.send(());
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}
