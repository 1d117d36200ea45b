//! `symlab new DIR`: a standalone report, anywhere on disk, that looks like the lab book.
//!
//! The report gets `book.toml` (the lab book's HTML and PDF settings, and where the engine
//! comes from), `src/SUMMARY.md`, a first chapter whose blocks show a formula, a table, a plot
//! and a self-check, the math font and `theme/symlab.css`, this checkout's `Cargo.lock` (so
//! chapter programs build against the dependency versions the engine is tested with) and a
//! `.gitignore`. The font, the CSS and the lock file are compiled into the binary
//! (`include_bytes!`) and written into the report, so a report keeps working when the
//! checkout moves, and a stock `mdbook build` needs nothing outside it.
//!
//! **Invariant:** a report is complete or absent. Everything is written into a staging
//! directory beside the target and renamed into place at the end; an error on the way removes
//! the staging directory, and an existing target is never touched.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;

/// The arguments of `symlab new`.
#[derive(Debug, Args)]
pub struct NewArguments {
    /// The directory to create; it must not exist yet.
    #[arg(value_name = "DIR")]
    pub directory: PathBuf,

    /// The report's title [default: the directory's name].
    #[arg(long, value_name = "TITLE")]
    pub title: Option<String>,

    /// The directory of the symlab crate the report's blocks use [default: crates/symlab of
    /// the checkout this symlab was built from].
    #[arg(long, value_name = "PATH", conflicts_with_all = ["engine_git", "engine_version"])]
    pub engine: Option<PathBuf>,

    /// Take the symlab crate from this git repository instead of a directory.
    #[arg(long, value_name = "URL", conflicts_with = "engine_version")]
    pub engine_git: Option<String>,

    /// Take this version of the symlab crate from crates.io instead of a directory.
    #[arg(long, value_name = "VERSION")]
    pub engine_version: Option<String>,
}

/// The math font of the pages, as the lab book ships it.
const MATH_FONT: &[u8] = include_bytes!("../../../book/assets/fonts/latinmodern-math.woff2");
/// The font's licence, shipped beside it.
const MATH_FONT_LICENCE: &str =
    include_str!("../../../book/assets/fonts/LICENSE-latinmodern-math.txt");
/// How block outputs look in HTML, as in the lab book.
const STYLESHEET: &str = include_str!("../../../theme/symlab.css");
/// The dependency versions the engine is built and tested with.
const LOCK_FILE: &str = include_str!("../../../Cargo.lock");
/// The first chapter.
const FIRST_CHAPTER: &str = include_str!("report_template/first-steps.md");

/// Where a report's engine comes from, as `book.toml` records it.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Engine {
    Path(PathBuf),
    Git(String),
    Version(String),
}

/// The `crates/symlab` of the checkout this binary was built from.
fn default_engine_directory() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../symlab")
}

/// Creates the report described by `arguments`; returns its directory.
pub fn create(arguments: &NewArguments) -> Result<PathBuf> {
    let target = absolute(&arguments.directory)?;
    if target.symlink_metadata().is_ok() {
        bail!(
            "{} already exists; `symlab new` makes a new directory: choose another name, or \
             remove the old one first",
            arguments.directory.display()
        );
    }
    let Some(name) = target
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
    else {
        bail!(
            "{} names no directory to create",
            arguments.directory.display()
        );
    };
    let parent = target
        .parent()
        .context("the new directory has no parent")?
        .to_path_buf();
    if !parent.is_dir() {
        bail!(
            "cannot create {}: its parent directory {} does not exist",
            arguments.directory.display(),
            parent.display()
        );
    }
    let engine = engine(arguments)?;
    let title = arguments.title.clone().unwrap_or_else(|| name.clone());
    let staging = parent.join(format!(".{name}.symlab-new-{}", std::process::id()));
    if staging.exists() {
        std::fs::remove_dir_all(&staging)
            .with_context(|| format!("removing the leftover {}", staging.display()))?;
    }
    let written = write_report(&staging, &title, &engine).and_then(|()| {
        std::fs::rename(&staging, &target)
            .with_context(|| format!("renaming {} to {}", staging.display(), target.display()))
    });
    if let Err(error) = written {
        let _ = std::fs::remove_dir_all(&staging);
        return Err(error.context(format!("creating the report {}", target.display())));
    }
    Ok(target)
}

/// `path` made absolute against the current directory, without resolving symbolic links
/// (the target does not exist yet).
fn absolute(path: &Path) -> Result<PathBuf> {
    std::path::absolute(path).with_context(|| format!("resolving {}", path.display()))
}

/// The engine the arguments ask for; a directory must hold the symlab crate.
fn engine(arguments: &NewArguments) -> Result<Engine> {
    if let Some(url) = &arguments.engine_git {
        return Ok(Engine::Git(url.clone()));
    }
    if let Some(version) = &arguments.engine_version {
        return Ok(Engine::Version(version.clone()));
    }
    let (directory, given) = match &arguments.engine {
        Some(directory) => (absolute(directory)?, true),
        None => (default_engine_directory(), false),
    };
    let manifest = directory.join("Cargo.toml");
    let package_name = std::fs::read_to_string(&manifest)
        .ok()
        .and_then(|text| text.parse::<toml::Table>().ok())
        .and_then(|table| {
            table
                .get("package")?
                .get("name")?
                .as_str()
                .map(str::to_string)
        });
    match package_name.as_deref() {
        Some("symlab") => {}
        Some(other) => bail!(
            "{} holds the crate `{other}`, not the engine crate `symlab`; give --engine the \
             directory crates/symlab of a symlab checkout",
            directory.display()
        ),
        None if given => bail!(
            "the engine directory {} has no symlab crate (no readable Cargo.toml); give \
             --engine the directory crates/symlab of a symlab checkout, or use --engine-git URL \
             or --engine-version VERSION",
            directory.display()
        ),
        None => bail!(
            "the engine crate of the checkout this symlab was built from, {}, is gone; give \
             --engine PATH (crates/symlab of a symlab checkout), --engine-git URL or \
             --engine-version VERSION",
            directory.display()
        ),
    }
    let directory = directory
        .canonicalize()
        .with_context(|| format!("resolving {}", directory.display()))?;
    Ok(Engine::Path(directory))
}

/// `text` as a TOML string.
fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_string()).to_string()
}

/// The report's `book.toml`.
fn book_toml(title: &str, engine: &Engine) -> String {
    let engine_line = match engine {
        Engine::Path(directory) => format!(
            "engine = {}",
            toml_string(&directory.display().to_string().replace('\\', "/"))
        ),
        Engine::Git(url) => format!("engine-git = {}", toml_string(url)),
        Engine::Version(version) => format!("engine-version = {}", toml_string(version)),
    };
    format!(
        "# A symlab report. `symlab build` here writes the site to target/book/html/ and the PDF to
# target/book/pdf/; `symlab serve` rebuilds on every change.
[book]
title = {title}
authors = []
language = \"en\"
src = \"src\"

[build]
build-dir = \"target/book\"

# The symlab preprocessor compiles and runs every ```rust,symlab block. The `symlab` command
# links it in; a stock `mdbook build` runs `command` instead (installed from a symlab checkout
# with `cargo install --path preprocessors/mdbook-symlab`).
[preprocessor.symlab]
command = \"mdbook-symlab\"
before = [\"links\"]
timeout = 120
# Where the engine comes from: `engine` is the directory of the symlab crate; `engine-git =
# \"URL\"` or `engine-version = \"VERSION\"` take it from a git repository or crates.io instead.
{engine_line}

[output.html]
additional-css = [\"theme/symlab.css\"]

[output.html.playground]
runnable = false

# The PDF, typeset by symlab: target/book/pdf/<title in lower case with dashes>.pdf. A stock
# `mdbook build` runs `command` (`cargo install --path crates/pdf` in a symlab checkout).
[output.pdf]
command = \"mdbook-symlab-pdf\"
paper = \"a4\"
font-size = 11
include-code = true
# subtitle = \"…\"
# affiliation = \"…\"
# date = \"2026-01-15\"
",
        title = toml_string(title),
    )
}

/// Writes every file of the report into `directory`, which must not exist.
fn write_report(directory: &Path, title: &str, engine: &Engine) -> Result<()> {
    let manifest = book_toml(title, engine);
    let files: [(&str, &[u8]); 8] = [
        ("book.toml", manifest.as_bytes()),
        (
            "src/SUMMARY.md",
            b"# Summary\n\n- [First steps](first-steps.md)\n",
        ),
        ("src/first-steps.md", FIRST_CHAPTER.as_bytes()),
        ("src/assets/fonts/latinmodern-math.woff2", MATH_FONT),
        (
            "src/assets/fonts/LICENSE-latinmodern-math.txt",
            MATH_FONT_LICENCE.as_bytes(),
        ),
        ("theme/symlab.css", STYLESHEET.as_bytes()),
        ("Cargo.lock", LOCK_FILE.as_bytes()),
        (".gitignore", b"/target\n"),
    ];
    std::fs::create_dir(directory).with_context(|| format!("creating {}", directory.display()))?;
    for (relative, contents) in files {
        let path = directory.join(relative);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        std::fs::write(&path, contents).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_book_toml_records_the_engine_and_the_lab_books_settings() {
        let manifest: toml::Table = book_toml(
            "A \"quoted\" title",
            &Engine::Path(PathBuf::from("/opt/symlab/crates/symlab")),
        )
        .parse()
        .unwrap();
        assert_eq!(
            manifest["book"]["title"].as_str(),
            Some("A \"quoted\" title")
        );
        assert_eq!(manifest["book"]["src"].as_str(), Some("src"));
        let symlab = &manifest["preprocessor"]["symlab"];
        assert_eq!(symlab["engine"].as_str(), Some("/opt/symlab/crates/symlab"));
        assert_eq!(
            manifest["output"]["html"]["additional-css"][0].as_str(),
            Some("theme/symlab.css")
        );
        assert_eq!(manifest["output"]["pdf"]["paper"].as_str(), Some("a4"));

        let git: toml::Table = book_toml("t", &Engine::Git("https://example.org/s.git".into()))
            .parse()
            .unwrap();
        assert_eq!(
            git["preprocessor"]["symlab"]["engine-git"].as_str(),
            Some("https://example.org/s.git")
        );
        assert!(git["preprocessor"]["symlab"].get("engine").is_none());
        let version: toml::Table = book_toml("t", &Engine::Version("0.1".into()))
            .parse()
            .unwrap();
        assert_eq!(
            version["preprocessor"]["symlab"]["engine-version"].as_str(),
            Some("0.1")
        );
    }

    #[test]
    fn the_default_engine_is_this_checkouts_symlab_crate() {
        let manifest =
            std::fs::read_to_string(default_engine_directory().join("Cargo.toml")).unwrap();
        assert!(manifest.contains("name = \"symlab\""), "{manifest}");
    }
}
