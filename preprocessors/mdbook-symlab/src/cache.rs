//! The output cache: a chapter whose inputs are unchanged is neither compiled nor run.
//!
//! The key is a SHA-256 over everything that can change a chapter's outputs: the generated
//! program (which holds every block's code), the block options, the engine crates' sources,
//! `Cargo.lock`, the toolchain version and this preprocessor's version.
//!
//! **Invariant:** an entry is written to a temporary file and renamed into place, and it
//! carries its own key and a digest of its payload; an entry that does not parse, belongs to
//! another key or fails its digest is ignored (and later overwritten), never used.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::run::ChapterOutputs;

/// Hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    digest.iter().map(|byte| format!("{byte:02x}")).collect()
}

/// Builds a cache key from named parts, in order.
#[derive(Default)]
pub struct KeyBuilder {
    hasher: Sha256,
}

impl KeyBuilder {
    /// Adds one named part; names and lengths are hashed too, so parts cannot run together.
    pub fn part(mut self, name: &str, bytes: &[u8]) -> KeyBuilder {
        self.hasher.update((name.len() as u64).to_le_bytes());
        self.hasher.update(name.as_bytes());
        self.hasher.update((bytes.len() as u64).to_le_bytes());
        self.hasher.update(bytes);
        self
    }

    /// The key as hex.
    pub fn finish(self) -> String {
        self.hasher
            .finalize()
            .iter()
            .map(|byte| format!("{byte:02x}"))
            .collect()
    }
}

#[derive(Serialize, Deserialize)]
struct Entry {
    key: String,
    payload_sha256: String,
    payload: String,
}

/// The cache directory, `target/symlab/cache`.
#[derive(Debug, Clone)]
pub struct OutputCache {
    directory: PathBuf,
}

impl OutputCache {
    /// A cache in `directory` (created on first store).
    pub fn new(directory: PathBuf) -> OutputCache {
        OutputCache { directory }
    }

    fn entry_path(&self, package: &str) -> PathBuf {
        self.directory.join(format!("{package}.json"))
    }

    /// The stored outputs of `package` if they were stored under `key` and are intact.
    pub fn load(&self, package: &str, key: &str) -> Option<ChapterOutputs> {
        let text = std::fs::read_to_string(self.entry_path(package)).ok()?;
        let entry: Entry = serde_json::from_str(&text).ok()?;
        if entry.key != key || sha256_hex(entry.payload.as_bytes()) != entry.payload_sha256 {
            return None;
        }
        serde_json::from_str(&entry.payload).ok()
    }

    /// Stores the outputs of `package` under `key`, atomically.
    pub fn store(&self, package: &str, key: &str, outputs: &ChapterOutputs) -> std::io::Result<()> {
        std::fs::create_dir_all(&self.directory)?;
        let payload = serde_json::to_string(outputs).map_err(std::io::Error::other)?;
        let entry = Entry {
            key: key.to_string(),
            payload_sha256: sha256_hex(payload.as_bytes()),
            payload,
        };
        let text = serde_json::to_string(&entry).map_err(std::io::Error::other)?;
        let final_path = self.entry_path(package);
        let temporary = final_path.with_extension(format!("tmp-{}", std::process::id()));
        std::fs::write(&temporary, text)?;
        std::fs::rename(&temporary, &final_path)
    }
}

/// A digest of the engine's sources: every file of the crate at `engine_crate` and of the
/// crates it depends on by path (through `workspace = true` entries too), in sorted order.
pub fn engine_digest(engine_crate: &Path) -> std::io::Result<String> {
    let mut crates = Vec::new();
    collect_path_crates(engine_crate, &mut crates);
    crates.sort();
    crates.dedup();
    let mut files = Vec::new();
    for crate_directory in &crates {
        collect_files(crate_directory, &mut files)?;
    }
    files.sort();
    let mut key = KeyBuilder::default();
    for file in files {
        let contents = std::fs::read(&file)?;
        key = key.part(&file.display().to_string(), &contents);
    }
    Ok(key.finish())
}

fn collect_path_crates(crate_directory: &Path, crates: &mut Vec<PathBuf>) {
    let Ok(crate_directory) = crate_directory.canonicalize() else {
        return;
    };
    if crates.contains(&crate_directory) {
        return;
    }
    crates.push(crate_directory.clone());
    let Ok(text) = std::fs::read_to_string(crate_directory.join("Cargo.toml")) else {
        return;
    };
    let Ok(manifest) = text.parse::<toml::Table>() else {
        return;
    };
    let workspace_dependencies = find_workspace_dependencies(&crate_directory);
    for section in ["dependencies", "build-dependencies"] {
        let Some(dependencies) = manifest.get(section).and_then(|value| value.as_table()) else {
            continue;
        };
        for (name, specification) in dependencies {
            let path = specification
                .get("path")
                .and_then(|path| path.as_str())
                .map(|path| crate_directory.join(path));
            let inherited = (specification
                .get("workspace")
                .and_then(|flag| flag.as_bool())
                == Some(true))
            .then_some(workspace_dependencies.as_ref())
            .flatten()
            .and_then(|(root, table)| {
                let path = table.get(name)?.get("path")?.as_str()?;
                Some(root.join(path))
            });
            if let Some(dependency) = path.or(inherited) {
                collect_path_crates(&dependency, crates);
            }
        }
    }
}

fn find_workspace_dependencies(crate_directory: &Path) -> Option<(PathBuf, toml::Table)> {
    let mut directory = crate_directory.parent();
    while let Some(candidate) = directory {
        if let Ok(text) = std::fs::read_to_string(candidate.join("Cargo.toml"))
            && let Ok(manifest) = text.parse::<toml::Table>()
            && let Some(workspace) = manifest.get("workspace").and_then(|value| value.as_table())
        {
            let dependencies = workspace
                .get("dependencies")
                .and_then(|value| value.as_table())
                .cloned()
                .unwrap_or_default();
            return Some((candidate.to_path_buf(), dependencies));
        }
        directory = candidate.parent();
    }
    None
}

fn collect_files(directory: &Path, files: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(directory)? {
        let entry = entry?;
        let path = entry.path();
        let name = entry.file_name();
        if name == "target" || name.to_string_lossy().starts_with('.') {
            continue;
        }
        if entry.file_type()?.is_dir() {
            collect_files(&path, files)?;
        } else {
            files.push(path);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::Shown;

    fn outputs() -> ChapterOutputs {
        ChapterOutputs {
            blocks: vec![vec![Shown::Text {
                text: "hello".into(),
            }]],
        }
    }

    #[test]
    fn an_entry_is_used_only_under_its_own_key() {
        let directory = tempfile::tempdir().unwrap();
        let cache = OutputCache::new(directory.path().to_path_buf());
        cache.store("chapter-a", "key-1", &outputs()).unwrap();
        assert_eq!(cache.load("chapter-a", "key-1"), Some(outputs()));
        assert_eq!(cache.load("chapter-a", "key-2"), None);
        assert_eq!(cache.load("chapter-b", "key-1"), None);
    }

    #[test]
    fn a_truncated_or_tampered_entry_is_ignored() {
        let directory = tempfile::tempdir().unwrap();
        let cache = OutputCache::new(directory.path().to_path_buf());
        cache.store("chapter-a", "key-1", &outputs()).unwrap();
        let path = directory.path().join("chapter-a.json");
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::write(&path, &text[..text.len() / 2]).unwrap();
        assert_eq!(cache.load("chapter-a", "key-1"), None);
        std::fs::write(&path, text.replace("hello", "HELLO")).unwrap();
        assert_eq!(cache.load("chapter-a", "key-1"), None);
    }

    #[test]
    fn key_parts_do_not_run_together() {
        let one = KeyBuilder::default().part("a", b"bc").finish();
        let other = KeyBuilder::default().part("ab", b"c").finish();
        assert_ne!(one, other);
    }
}
