//! `symlab serve`: the site on a local port, rebuilt when a source changes, pages reloaded.
//!
//! A small HTTP/1.1 file server on 127.0.0.1 serves `target/book/html` (`target/book/handout/html` with `--handout`). Pages get a short
//! script injected on the way out (never written to disk) that asks `/__symlab/version`
//! once a second and reloads when a rebuild finished. The watcher polls modification times of
//! the book sources, `book.toml` and the crates, which needs no platform-specific API.
//!
//! **Invariant:** a failed rebuild changes nothing that is served; its error is printed and
//! the previous site stays up.

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, SystemTime};

use anyhow::{Context, Result};
use mdbook_symlab::solutions::Edition;

use crate::console::Console;

const RELOAD_SCRIPT: &str = "<script>(function(){var v=null;setInterval(function(){fetch('/__symlab/version').then(function(r){return r.text()}).then(function(t){if(v===null){v=t}else if(t!==v){location.reload()}}).catch(function(){})},1000)})();</script>";

/// Builds, serves on `port`, and rebuilds on change until interrupted.
pub fn serve(root: &Path, port: u16, edition: Edition, console: Console) -> Result<()> {
    if let Err(error) = crate::build(root, edition, console) {
        console.error(&format!("{error:#}"));
    }
    let book = root.join("target").join("book");
    let site = match edition {
        Edition::Full => book.join("html"),
        Edition::Handout => book.join("handout").join("html"),
    };
    let version = Arc::new(AtomicU64::new(1));
    let listener = TcpListener::bind(("127.0.0.1", port))
        .with_context(|| format!("listening on 127.0.0.1:{port}"))?;
    console.finished(&format!(
        "serving http://127.0.0.1:{port}/ (Ctrl-C to stop)"
    ));
    {
        let site = site.clone();
        let version = version.clone();
        std::thread::spawn(move || {
            for stream in listener.incoming().flatten() {
                let site = site.clone();
                let version = version.clone();
                std::thread::spawn(move || {
                    let _ = answer(stream, &site, version.load(Ordering::SeqCst));
                });
            }
        });
    }
    let watched = [
        root.join("book"),
        root.join("src"),
        root.join("book.toml"),
        root.join("crates"),
        root.join("theme"),
    ];
    let mut snapshot = modification_times(&watched);
    loop {
        std::thread::sleep(Duration::from_millis(500));
        let current = modification_times(&watched);
        if current == snapshot {
            continue;
        }
        snapshot = current;
        console.progress("change seen, rebuilding");
        let started = std::time::Instant::now();
        match crate::build(root, edition, console) {
            Ok(_) => {
                version.fetch_add(1, Ordering::SeqCst);
                console.finished(&format!(
                    "rebuilt in {:.2} s",
                    started.elapsed().as_secs_f64()
                ));
            }
            Err(error) => {
                console.error(&format!("{error:#}"));
                console.finished("the previous site is still served");
            }
        }
    }
}

fn modification_times(paths: &[PathBuf]) -> BTreeMap<PathBuf, SystemTime> {
    let mut times = BTreeMap::new();
    let mut stack: Vec<PathBuf> = paths.to_vec();
    while let Some(path) = stack.pop() {
        let Ok(metadata) = std::fs::metadata(&path) else {
            continue;
        };
        if metadata.is_dir() {
            if path.file_name().is_some_and(|name| name == "target") {
                continue;
            }
            if let Ok(entries) = std::fs::read_dir(&path) {
                stack.extend(entries.flatten().map(|entry| entry.path()));
            }
        } else if let Ok(modified) = metadata.modified() {
            times.insert(path, modified);
        }
    }
    times
}

fn answer(mut stream: TcpStream, site: &Path, version: u64) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    let mut request_line = String::new();
    BufReader::new(&stream).read_line(&mut request_line)?;
    let path = request_line.split_whitespace().nth(1).unwrap_or("/");
    let path = path.split(['?', '#']).next().unwrap_or("/");
    if path == "/__symlab/version" {
        return respond(
            &mut stream,
            "200 OK",
            "text/plain",
            version.to_string().as_bytes(),
        );
    }
    let relative = percent_decode(path.trim_start_matches('/'));
    if relative.split('/').any(|part| part == "..") {
        return respond(&mut stream, "403 Forbidden", "text/plain", b"forbidden");
    }
    let mut file = site.join(&relative);
    if file.is_dir() {
        file = file.join("index.html");
    }
    match std::fs::read(&file) {
        Ok(mut body) => {
            let content_type = content_type(&file);
            if content_type.starts_with("text/html") {
                let page = String::from_utf8_lossy(&body)
                    .replace("</body>", &format!("{RELOAD_SCRIPT}</body>"));
                body = page.into_bytes();
            }
            respond(&mut stream, "200 OK", content_type, &body)
        }
        Err(_) => respond(&mut stream, "404 Not Found", "text/plain", b"not found"),
    }
}

fn respond(
    stream: &mut TcpStream,
    status: &str,
    content_type: &str,
    body: &[u8],
) -> std::io::Result<()> {
    write!(
        stream,
        "HTTP/1.1 {status}\r\nContent-Type: {content_type}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n",
        body.len()
    )?;
    stream.write_all(body)
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|extension| extension.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("css") => "text/css",
        Some("js") => "text/javascript",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("woff2") => "font/woff2",
        Some("woff") => "font/woff",
        Some("ttf") => "font/ttf",
        Some("json") => "application/json",
        Some("pdf") => "application/pdf",
        _ => "application/octet-stream",
    }
}

fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut index = 0;
    while index < bytes.len() {
        if bytes[index] == b'%'
            && index + 2 < bytes.len()
            && index + 2 < bytes.len()
            && let Ok(value) = u8::from_str_radix(&text[index + 1..index + 3], 16)
        {
            decoded.push(value);
            index += 3;
            continue;
        }
        decoded.push(bytes[index]);
        index += 1;
    }
    String::from_utf8_lossy(&decoded).into_owned()
}
