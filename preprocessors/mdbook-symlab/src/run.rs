//! Running a chapter program under a time limit and collecting what each block showed.
//!
//! The program's standard output is read while it runs, so block starts are seen as they
//! happen: the time limit is enforced per chapter, extended for a block that declares its own
//! `timeout=N`, and a time-out names the block that was running.
//!
//! **Invariant:** the outputs of a block are kept in the order the program produced them; a
//! block's plain text beyond [`TEXT_LIMIT_PER_BLOCK`] is cut with a note saying how much, and
//! a program that prints more than [`STREAM_LIMIT`] in all is stopped.

use std::io::Read;
use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use symlab_outputs::{Record, STREAM_ENV, StreamItem, StreamReader};

/// Plain text kept per block; the rest is replaced by a note.
pub const TEXT_LIMIT_PER_BLOCK: usize = 64 * 1024;
/// Total output after which a program is stopped.
pub const STREAM_LIMIT: usize = 64 * 1024 * 1024;

/// One thing a block showed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shown", rename_all = "snake_case")]
pub enum Shown {
    /// Plain text the block printed.
    Text {
        /// The text.
        text: String,
    },
    /// A structured output.
    Record {
        /// The record.
        record: Record,
    },
}

/// The outputs of every block of a chapter that ran to the end.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ChapterOutputs {
    /// `blocks[i]` is what block `i` showed.
    pub blocks: Vec<Vec<Shown>>,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RunOutcome {
    /// Every block ran.
    Completed(ChapterOutputs),
    /// A block failed: panicked, returned an error, or (`expect_error`) did not fail.
    BlockFailed {
        /// The failing block.
        block: usize,
        /// The failure record.
        record: Record,
    },
    /// The time limit ran out in `block`.
    TimedOut {
        /// The block that was running.
        block: Option<usize>,
        /// The limit that ran out.
        limit: Duration,
    },
    /// The program printed more than [`STREAM_LIMIT`].
    TooMuchOutput {
        /// The block that was running.
        block: Option<usize>,
    },
    /// The program ended without finishing and without saying why.
    Vanished {
        /// The block that was running.
        block: Option<usize>,
        /// How it ended.
        status: String,
        /// The end of its standard error.
        stderr_tail: String,
    },
}

/// Limits for one run.
#[derive(Debug, Clone)]
pub struct RunLimits {
    /// The chapter's time limit.
    pub chapter: Duration,
    /// Per-block limits from `timeout=N`, by block index.
    pub per_block: Vec<Option<Duration>>,
    /// Address-space limit of the program in bytes (enforced on Unix).
    pub memory_bytes: Option<u64>,
}

/// Runs `executable` in `working_directory` and collects its outputs.
pub fn run_chapter_program(
    executable: &Path,
    working_directory: &Path,
    n_blocks: usize,
    limits: &RunLimits,
) -> std::io::Result<RunOutcome> {
    std::fs::create_dir_all(working_directory)?;
    let mut command = Command::new(executable);
    limit_memory(&mut command, limits.memory_bytes);
    let mut child = command
        .current_dir(working_directory)
        .env(STREAM_ENV, "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()?;
    let (sender, receiver) = mpsc::channel::<Vec<u8>>();
    let mut stdout = child.stdout.take().expect("stdout was piped");
    let stdout_reader = std::thread::spawn(move || {
        let mut buffer = vec![0u8; 64 * 1024];
        while let Ok(count) = stdout.read(&mut buffer) {
            if count == 0 || sender.send(buffer[..count].to_vec()).is_err() {
                break;
            }
        }
    });
    let mut stderr = child.stderr.take().expect("stderr was piped");
    let stderr_reader = std::thread::spawn(move || {
        let mut collected = Vec::new();
        let mut buffer = [0u8; 8192];
        while let Ok(count) = stderr.read(&mut buffer) {
            if count == 0 {
                break;
            }
            collected.extend_from_slice(&buffer[..count]);
            if collected.len() > 256 * 1024 {
                collected.drain(..collected.len() - 128 * 1024);
            }
        }
        collected
    });

    let started = Instant::now();
    let mut deadline = started + limits.chapter;
    let mut collector = Collector::new(n_blocks);
    let mut reader = StreamReader::default();
    let mut undecoded: Vec<u8> = Vec::new();
    let mut total_bytes = 0usize;
    let mut items = Vec::new();
    let interrupted = loop {
        let now = Instant::now();
        if now >= deadline {
            break Some(RunOutcome::TimedOut {
                block: collector.current,
                limit: deadline - started,
            });
        }
        match receiver.recv_timeout(deadline - now) {
            Ok(bytes) => {
                total_bytes += bytes.len();
                if total_bytes > STREAM_LIMIT {
                    break Some(RunOutcome::TooMuchOutput {
                        block: collector.current,
                    });
                }
                undecoded.extend_from_slice(&bytes);
                let valid = decodable_prefix(&undecoded);
                let text = String::from_utf8_lossy(&undecoded[..valid]).into_owned();
                undecoded.drain(..valid);
                reader.push(&text, &mut items);
                for item in items.drain(..) {
                    if let Some(StreamItem::Record(Record::BlockStart { block })) =
                        collector.accept(item)
                        && let Some(Some(block_limit)) = limits.per_block.get(block)
                    {
                        deadline = deadline.max(Instant::now() + *block_limit);
                    }
                }
            }
            Err(mpsc::RecvTimeoutError::Timeout) => continue,
            Err(mpsc::RecvTimeoutError::Disconnected) => break None,
        }
    };
    if let Some(outcome) = interrupted {
        let _ = child.kill();
        let _ = child.wait();
        drop(receiver);
        let _ = stdout_reader.join();
        let _ = stderr_reader.join();
        return Ok(outcome);
    }
    reader.push(&String::from_utf8_lossy(&undecoded), &mut items);
    reader.finish(&mut items);
    for item in items.drain(..) {
        collector.accept(item);
    }
    let status = child.wait()?;
    let _ = stdout_reader.join();
    let stderr_bytes = stderr_reader.join().unwrap_or_default();
    Ok(collector.finish(status, &stderr_bytes))
}

/// Caps the child's address space so that a block that allocates without bound fails with an
/// allocation error instead of exhausting the machine, and (on Linux) ties the child's life
/// to this process.
#[cfg(unix)]
fn limit_memory(command: &mut Command, bytes: Option<u64>) {
    use std::os::unix::process::CommandExt;
    // SAFETY: the closure runs in the child between fork and exec, where only
    // async-signal-safe functions may be called; prctl and setrlimit are system calls, and the
    // closure neither allocates nor takes locks.
    unsafe {
        command.pre_exec(move || {
            // The chapter program dies with the preprocessor: a build killed mid-run (Ctrl-C,
            // a kill from the tests) leaves no block running on its own. Linux only; the
            // closed stdout pipe ends the program elsewhere at its next output.
            #[cfg(target_os = "linux")]
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            let Some(bytes) = bytes else { return Ok(()) };
            let limit = libc::rlimit {
                rlim_cur: bytes as libc::rlim_t,
                rlim_max: bytes as libc::rlim_t,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
}

#[cfg(not(unix))]
fn limit_memory(_command: &mut Command, _bytes: Option<u64>) {}

/// Length of the longest prefix that does not end inside a UTF-8 sequence.
fn decodable_prefix(bytes: &[u8]) -> usize {
    match std::str::from_utf8(bytes) {
        Ok(_) => bytes.len(),
        Err(error) if error.error_len().is_none() => error.valid_up_to(),
        Err(_) => bytes.len(),
    }
}

struct Collector {
    outputs: ChapterOutputs,
    text_bytes: Vec<usize>,
    current: Option<usize>,
    failure: Option<(usize, Record)>,
    finished: bool,
}

impl Collector {
    fn new(n_blocks: usize) -> Collector {
        Collector {
            outputs: ChapterOutputs {
                blocks: vec![Vec::new(); n_blocks],
            },
            text_bytes: vec![0; n_blocks],
            current: None,
            failure: None,
            finished: false,
        }
    }

    /// Files one stream item under the current block; returns block starts to the caller.
    fn accept(&mut self, item: StreamItem) -> Option<StreamItem> {
        match item {
            StreamItem::Record(Record::BlockStart { block })
                if block < self.outputs.blocks.len() =>
            {
                self.current = Some(block);
                return Some(StreamItem::Record(Record::BlockStart { block }));
            }
            StreamItem::Record(Record::ChapterEnd) => self.finished = true,
            StreamItem::Record(record @ (Record::Failure { .. } | Record::UnexpectedSuccess)) => {
                self.failure = Some((self.current.unwrap_or(0), record));
            }
            StreamItem::Record(record) => self.push(Shown::Record { record }),
            StreamItem::Text(text) => self.push_text(&text),
            StreamItem::Malformed(line) => self.push_text(&line),
        }
        None
    }

    fn push(&mut self, shown: Shown) {
        if let Some(block) = self.current {
            self.outputs.blocks[block].push(shown);
        }
    }

    fn push_text(&mut self, text: &str) {
        let Some(block) = self.current else { return };
        let already = self.text_bytes[block];
        self.text_bytes[block] += text.len();
        if already >= TEXT_LIMIT_PER_BLOCK {
            return;
        }
        let room = TEXT_LIMIT_PER_BLOCK - already;
        let kept = if text.len() <= room {
            text.to_string()
        } else {
            let mut cut = room;
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            format!(
                "{}\n[symlab: output cut here; this block printed more than {} KiB of text]\n",
                &text[..cut],
                TEXT_LIMIT_PER_BLOCK / 1024
            )
        };
        match self.outputs.blocks[block].last_mut() {
            Some(Shown::Text { text: previous }) => previous.push_str(&kept),
            _ => self.outputs.blocks[block].push(Shown::Text { text: kept }),
        }
    }

    fn finish(self, status: ExitStatus, stderr: &[u8]) -> RunOutcome {
        if let Some((block, record)) = self.failure {
            return RunOutcome::BlockFailed { block, record };
        }
        if self.finished && status.success() {
            return RunOutcome::Completed(self.outputs);
        }
        let stderr_text = String::from_utf8_lossy(stderr);
        let tail: Vec<&str> = stderr_text.lines().rev().take(20).collect();
        RunOutcome::Vanished {
            block: self.current,
            status: describe_status(status),
            stderr_tail: tail.into_iter().rev().collect::<Vec<_>>().join("\n"),
        }
    }
}

fn describe_status(status: ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(signal) = status.signal() {
            let name = match signal {
                9 => " (SIGKILL: killed, e.g. out of memory)",
                11 => " (SIGSEGV: the program crashed, e.g. a stack overflow)",
                6 => " (SIGABRT: the program aborted)",
                _ => "",
            };
            return format!("killed by signal {signal}{name}");
        }
    }
    match status.code() {
        Some(code) => format!("exit code {code}"),
        None => status.to_string(),
    }
}
