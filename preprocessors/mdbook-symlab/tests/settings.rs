//! `[preprocessor.symlab]` as the preprocessor reads it: the engine's source, the edition, and
//! the errors for values it cannot use.

use std::path::PathBuf;

use mdbook_symlab::solutions::Edition;
use mdbook_symlab::{EngineSource, Error as PreprocessError, Settings};

fn settings(text: &str) -> Result<Settings, PreprocessError> {
    Settings::from_table(&text.parse::<toml::Table>().unwrap())
}

#[test]
fn handout_is_a_yes_or_no_setting() {
    assert_eq!(settings("").unwrap().edition, Edition::Full);
    assert_eq!(
        settings("handout = true").unwrap().edition,
        Edition::Handout
    );
    let error = settings("handout = \"yes\"").unwrap_err().to_string();
    assert!(error.contains("`handout"), "{error}");
}

#[test]
fn the_engine_comes_from_a_path_a_git_repository_or_a_version() {
    assert_eq!(
        settings("").unwrap().engine,
        EngineSource::Path(PathBuf::from("crates/symlab"))
    );
    assert_eq!(
        settings("engine = \"/opt/symlab/crates/symlab\"")
            .unwrap()
            .engine,
        EngineSource::Path(PathBuf::from("/opt/symlab/crates/symlab"))
    );
    assert_eq!(
        settings("engine-git = \"https://example.org/symlab.git\"")
            .unwrap()
            .engine,
        EngineSource::Git("https://example.org/symlab.git".to_string())
    );
    assert_eq!(
        settings("engine-version = \"0.1\"").unwrap().engine,
        EngineSource::Version("0.1".to_string())
    );
}

#[test]
fn two_engine_sources_are_an_error_naming_both() {
    let error = settings("engine = \"crates/symlab\"\nengine-version = \"0.1\"")
        .unwrap_err()
        .to_string();
    assert!(error.contains("`engine`"), "{error}");
    assert!(error.contains("`engine-version`"), "{error}");
    let error = settings("engine-git = 3").unwrap_err().to_string();
    assert!(error.contains("URL of the git repository"), "{error}");
}

#[test]
fn each_engine_source_becomes_the_chapter_crates_dependency() {
    let root = tempfile::tempdir().unwrap();
    let engine = root.path().join("engine");
    std::fs::create_dir_all(&engine).unwrap();
    std::fs::write(engine.join("Cargo.toml"), "[package]\n").unwrap();
    let path = EngineSource::Path(PathBuf::from("engine"));
    assert_eq!(
        path.dependency(root.path()).unwrap(),
        format!(
            "{{ path = \"{}\" }}",
            engine.canonicalize().unwrap().display()
        )
    );
    assert_eq!(
        EngineSource::Git("https://example.org/s.git".into())
            .dependency(root.path())
            .unwrap(),
        "{ git = \"https://example.org/s.git\" }"
    );
    assert_eq!(
        EngineSource::Version("0.1.0".into())
            .dependency(root.path())
            .unwrap(),
        "{ version = \"0.1.0\" }"
    );
    let missing = EngineSource::Path(PathBuf::from("nowhere"))
        .dependency(root.path())
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("the engine crate `nowhere`") && missing.contains("has no Cargo.toml"),
        "{missing}"
    );
}
