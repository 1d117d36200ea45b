//! The Typst world of one compilation: the generated document, images, and embedded fonts.
//!
//! **Invariant:** compilation sees nothing of the machine it runs on. The main source and every
//! image are in memory, fonts are those of `typst-assets` (compiled into the binary), there are
//! no packages, and "today" is the date the caller fixed, so the same input gives the same PDF
//! on every machine.

use std::collections::{BTreeMap, HashMap};
use std::sync::OnceLock;

use typst::diag::{FileError, FileResult};
use typst::foundations::{Bytes, Datetime, Duration};
use typst::syntax::{FileId, RootedPath, Source, VirtualPath, VirtualRoot};
use typst::text::{Font, FontBook};
use typst::utils::LazyHash;
use typst::{Library, LibraryExt, World};

/// The path of the generated main file inside the virtual project.
pub const MAIN_PATH: &str = "/book.typ";

/// The fonts every compilation uses, loaded once per process.
struct Fonts {
    book: LazyHash<FontBook>,
    fonts: Vec<Font>,
}

fn fonts() -> &'static Fonts {
    static FONTS: OnceLock<Fonts> = OnceLock::new();
    FONTS.get_or_init(|| {
        let fonts: Vec<Font> = typst_assets::fonts()
            .flat_map(|data| Font::iter(Bytes::new(data)))
            .collect();
        let book = LazyHash::new(FontBook::from_fonts(&fonts));
        Fonts { book, fonts }
    })
}

fn library() -> &'static LazyHash<Library> {
    static LIBRARY: OnceLock<LazyHash<Library>> = OnceLock::new();
    LIBRARY.get_or_init(|| LazyHash::new(Library::default()))
}

/// A file id in the virtual project.
pub fn file_id(path: &str) -> FileId {
    let virtual_path = VirtualPath::new(path).expect("the renderer makes only valid paths");
    RootedPath::new(VirtualRoot::Project, virtual_path).intern()
}

/// One compilation's inputs.
pub struct BookWorld {
    main: Source,
    files: HashMap<FileId, Bytes>,
    today: Datetime,
}

impl BookWorld {
    /// A world whose main file is `source`, with extra files (images) at virtual paths.
    pub fn new(source: String, files: BTreeMap<String, Vec<u8>>, today: Datetime) -> BookWorld {
        BookWorld {
            main: Source::new(file_id(MAIN_PATH), source),
            files: files
                .into_iter()
                .map(|(path, bytes)| (file_id(&path), Bytes::new(bytes)))
                .collect(),
            today,
        }
    }

    /// The main source.
    pub fn main_source(&self) -> &Source {
        &self.main
    }
}

impl World for BookWorld {
    fn library(&self) -> &LazyHash<Library> {
        library()
    }

    fn book(&self) -> &LazyHash<FontBook> {
        &fonts().book
    }

    fn main(&self) -> FileId {
        self.main.id()
    }

    fn source(&self, id: FileId) -> FileResult<Source> {
        if id == self.main.id() {
            Ok(self.main.clone())
        } else {
            Err(FileError::NotSource)
        }
    }

    fn file(&self, id: FileId) -> FileResult<Bytes> {
        if id == self.main.id() {
            return Ok(Bytes::from_string(self.main.clone()));
        }
        self.files
            .get(&id)
            .cloned()
            .ok_or_else(|| FileError::NotFound(id.vpath().get_without_slash().to_string().into()))
    }

    fn font(&self, index: usize) -> Option<Font> {
        fonts().fonts.get(index).cloned()
    }

    fn today(&self, _offset: Option<Duration>) -> Option<Datetime> {
        Some(self.today)
    }
}
