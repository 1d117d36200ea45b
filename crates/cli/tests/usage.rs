//! The command line as a user meets it: `--version`, `--help` for the command and every
//! subcommand, usage errors (exit code 2, with a suggestion for a mistyped flag or command),
//! failed commands (exit code 1, with a message that says what to do), plain text when piped,
//! colour on a terminal unless `NO_COLOR` is set, and `symlab new` refusing what it cannot do
//! completely. None of these builds a chapter, so none compiles the engine.

mod support;

use std::path::Path;
use std::process::{Command, Output};

use support::{files_below, repository_root};

fn symlab(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_symlab"))
        .args(arguments)
        .env_remove("NO_COLOR")
        .output()
        .unwrap()
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn version_prints_the_package_version() {
    let output = symlab(&["--version"]);
    assert_eq!(output.status.code(), Some(0));
    assert_eq!(stdout(&output).trim(), "symlab 0.1.0");
}

#[test]
fn help_lists_every_command_and_every_command_has_help() {
    let output = symlab(&["--help"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let help = stdout(&output);
    for expected in [
        "Usage: symlab [OPTIONS]",
        "build",
        "serve",
        "test",
        "clean",
        "new",
        "--quiet",
        "--verbose",
        "--version",
    ] {
        assert!(help.contains(expected), "`{expected}` in:\n{help}");
    }
    for (command, option) in [
        ("build", "[DIR]"),
        ("serve", "--port"),
        ("test", "[DIR]"),
        ("clean", "[DIR]"),
        ("new", "--engine-git"),
    ] {
        let output = symlab(&[command, "--help"]);
        assert_eq!(
            output.status.code(),
            Some(0),
            "{command}: {}",
            stderr(&output)
        );
        let help = stdout(&output);
        assert!(
            help.contains(&format!("Usage: symlab {command}")),
            "{command}:\n{help}"
        );
        assert!(
            help.contains(option),
            "{command} --help names {option}:\n{help}"
        );
    }
}

#[test]
fn a_mistyped_flag_is_a_usage_error_with_a_suggestion() {
    let output = symlab(&["build", "--verbos"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("unexpected argument '--verbos'"),
        "{message}"
    );
    assert!(
        message.contains("a similar argument exists: '--verbose'"),
        "{message}"
    );
    assert!(
        !message.contains('\x1b'),
        "piped, the message is plain text:\n{message:?}"
    );
}

#[test]
fn a_mistyped_command_is_a_usage_error_with_a_suggestion() {
    let output = symlab(&["biuld"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("unrecognized subcommand 'biuld'"),
        "{message}"
    );
    assert!(
        message.contains("a similar subcommand exists: 'build'"),
        "{message}"
    );
}

#[test]
fn quiet_and_verbose_together_are_a_usage_error() {
    let output = symlab(&["-q", "-v", "build"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("cannot be used with"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_directory_without_book_toml_is_not_a_book() {
    let directory = tempfile::tempdir().unwrap();
    for command in ["build", "test", "clean"] {
        let output = symlab(&[command, directory.path().to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(1), "{command}");
        let message = stderr(&output);
        assert!(
            message.contains("is not a book: it has no book.toml"),
            "{command}: {message}"
        );
        assert!(message.contains("symlab new DIR"), "{message}");
    }
    assert!(
        files_below(directory.path()).is_empty(),
        "nothing was written"
    );
}

#[test]
fn handout_is_a_flag_of_build_serve_and_the_bare_command() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().to_str().unwrap();
    // Parsed (the book is then refused with exit code 1, not a usage error with 2).
    for arguments in [
        vec!["build", "--handout", path],
        vec!["--handout", "--book", path],
    ] {
        let output = symlab(&arguments);
        assert_eq!(output.status.code(), Some(1), "{arguments:?}");
        assert!(stderr(&output).contains("is not a book"), "{arguments:?}");
    }
    let help = symlab(&["serve", "--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains("--handout"));
    let misplaced = symlab(&["test", "--handout", path]);
    assert_eq!(misplaced.status.code(), Some(2), "test has no handout");
    assert!(
        files_below(directory.path()).is_empty(),
        "nothing was written"
    );
}

#[test]
fn a_book_whose_engine_is_missing_fails_with_exit_code_1_naming_it() {
    let directory = tempfile::tempdir().unwrap();
    std::fs::create_dir(directory.path().join("src")).unwrap();
    std::fs::write(
        directory.path().join("src/SUMMARY.md"),
        "# Summary\n\n- [One](one.md)\n",
    )
    .unwrap();
    std::fs::write(
        directory.path().join("src/one.md"),
        "# One\n\n```rust,symlab\nshow!(1);\n```\n",
    )
    .unwrap();
    std::fs::write(
        directory.path().join("book.toml"),
        "[book]\ntitle = \"t\"\nsrc = \"src\"\n\n[preprocessor.symlab]\nengine = \"/nonexistent/symlab\"\n",
    )
    .unwrap();
    let output = symlab(&["build", "--book", directory.path().to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    let message = stderr(&output);
    assert!(
        message.contains("the engine crate `/nonexistent/symlab`")
            && message.contains("has no Cargo.toml"),
        "{message}"
    );
    assert!(
        !directory.path().join("target/book/html").exists(),
        "no site was written"
    );
}

/// The names of the entries of `parent`, sorted.
fn entries(parent: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(parent)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn new_refuses_an_existing_target_and_leaves_it_alone() {
    let parent = tempfile::tempdir().unwrap();
    let target = parent.path().join("report");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("notes.txt"), "mine").unwrap();
    let output = symlab(&["new", target.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("already exists"),
        "{}",
        stderr(&output)
    );
    assert_eq!(
        files_below(&target),
        vec![Path::new("notes.txt").to_path_buf()]
    );
    assert_eq!(entries(parent.path()), vec!["report".to_string()]);
}

#[test]
fn new_refuses_a_missing_engine_and_makes_nothing() {
    let parent = tempfile::tempdir().unwrap();
    let target = parent.path().join("report");
    let output = symlab(&[
        "new",
        target.to_str().unwrap(),
        "--engine",
        "/nonexistent/crates/symlab",
    ]);
    assert_eq!(output.status.code(), Some(1));
    let message = stderr(&output);
    assert!(
        message.contains("the engine directory /nonexistent/crates/symlab has no symlab crate"),
        "{message}"
    );
    assert!(
        entries(parent.path()).is_empty(),
        "{:?}",
        entries(parent.path())
    );

    let not_the_engine = repository_root().join("crates/cas");
    let output = symlab(&[
        "new",
        target.to_str().unwrap(),
        "--engine",
        not_the_engine.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("holds the crate `symlab-cas`, not the engine crate"),
        "{}",
        stderr(&output)
    );
    assert!(entries(parent.path()).is_empty());
}

#[test]
fn new_refuses_a_target_whose_parent_is_missing() {
    let parent = tempfile::tempdir().unwrap();
    let target = parent.path().join("missing/report");
    let output = symlab(&["new", target.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1));
    assert!(
        stderr(&output).contains("its parent directory"),
        "{}",
        stderr(&output)
    );
    assert!(entries(parent.path()).is_empty());
}

#[test]
fn the_engine_sources_of_new_are_exclusive() {
    let parent = tempfile::tempdir().unwrap();
    let target = parent.path().join("report");
    let output = symlab(&[
        "new",
        target.to_str().unwrap(),
        "--engine-git",
        "https://example.org/symlab.git",
        "--engine-version",
        "0.1",
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(entries(parent.path()).is_empty());
}

#[test]
fn new_writes_a_complete_report_that_records_its_engine() {
    let parent = tempfile::tempdir().unwrap();
    let target = parent.path().join("my-report");
    let output = symlab(&[
        "new",
        target.to_str().unwrap(),
        "--title",
        "Lab 2: \"filters\"",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert_eq!(entries(parent.path()), vec!["my-report".to_string()]);
    let files: Vec<String> = files_below(&target)
        .iter()
        .map(|path| path.display().to_string())
        .collect();
    assert_eq!(
        files,
        [
            ".gitignore",
            "Cargo.lock",
            "book.toml",
            "src/SUMMARY.md",
            "src/assets/fonts/LICENSE-latinmodern-math.txt",
            "src/assets/fonts/latinmodern-math.woff2",
            "src/first-steps.md",
            "theme/symlab.css",
        ]
    );
    let manifest: toml::Table = std::fs::read_to_string(target.join("book.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(
        manifest["book"]["title"].as_str(),
        Some("Lab 2: \"filters\"")
    );
    let engine = repository_root().join("crates/symlab");
    assert_eq!(
        manifest["preprocessor"]["symlab"]["engine"].as_str(),
        Some(engine.to_str().unwrap()),
        "the engine is this checkout's crates/symlab, by absolute path"
    );
    assert_eq!(
        std::fs::read(target.join("theme/symlab.css")).unwrap(),
        std::fs::read(repository_root().join("theme/symlab.css")).unwrap()
    );
    assert_eq!(
        std::fs::read(target.join("src/assets/fonts/latinmodern-math.woff2")).unwrap(),
        std::fs::read(repository_root().join("book/assets/fonts/latinmodern-math.woff2")).unwrap()
    );
    let chapter = std::fs::read_to_string(target.join("src/first-steps.md")).unwrap();
    for shown in ["show!(", "Table::new(", "plot(", "assert!("] {
        assert!(chapter.contains(shown), "the first chapter uses {shown}");
    }
    assert_eq!(
        std::fs::read_to_string(target.join(".gitignore")).unwrap(),
        "/target\n"
    );

    let git = parent.path().join("from-git");
    let output = symlab(&[
        "new",
        git.to_str().unwrap(),
        "--engine-git",
        "https://example.org/symlab.git",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let manifest: toml::Table = std::fs::read_to_string(git.join("book.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(
        manifest["preprocessor"]["symlab"]["engine-git"].as_str(),
        Some("https://example.org/symlab.git")
    );
    assert!(manifest["preprocessor"]["symlab"].get("engine").is_none());
}

/// Runs `symlab` on a pseudo-terminal (util-linux `script`), so that it sees a terminal.
fn symlab_on_a_terminal(arguments: &str, no_colour: bool) -> String {
    let mut command = Command::new("script");
    command
        .arg("--quiet")
        .arg("--return")
        .arg("--command")
        .arg(format!("{} {arguments}", env!("CARGO_BIN_EXE_symlab")))
        .arg("/dev/null");
    if no_colour {
        command.env("NO_COLOR", "1");
    } else {
        command.env_remove("NO_COLOR");
    }
    let output = command.env("TERM", "xterm").output().expect(
        "`script` (util-linux) runs a command on a pseudo-terminal; it is part of every Debian",
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn diagnostics_are_coloured_on_a_terminal_unless_no_color_is_set() {
    let directory = tempfile::tempdir().unwrap();
    let arguments = format!("build {}", directory.path().display());
    let coloured = symlab_on_a_terminal(&arguments, false);
    assert!(coloured.contains("is not a book"), "{coloured:?}");
    assert!(
        coloured.contains("\x1b[1;31merror:\x1b[0m"),
        "a red `error:` on a terminal: {coloured:?}"
    );
    let plain = symlab_on_a_terminal(&arguments, true);
    assert!(plain.contains("error: "), "{plain:?}");
    assert!(!plain.contains('\x1b'), "NO_COLOR: no escapes: {plain:?}");

    let usage = symlab_on_a_terminal("build --verbos", false);
    assert!(
        usage.contains('\x1b'),
        "clap colours its usage error: {usage:?}"
    );
    let usage = symlab_on_a_terminal("build --verbos", true);
    assert!(!usage.contains('\x1b'), "{usage:?}");
}
