//! End-to-end tests of the handout: one source, built as the full book and with `--handout`,
//! and both sites served under a sub-path as a static host would serve them.
//!
//! A chapter of a fixture copy holds every kind of solution part (a `solution` block with a
//! result, a solution figure, a `::: solution` section with prose, math and a block) next to
//! the task: headings, given data, a given figure and a code scaffold. The handout must hold
//! all of the task and none of the solution, in every file of its site and in its PDF's text
//! (read with poppler's `pdftotext`); the full book must hold both, so that every absence
//! checked in the handout could have failed.

mod support;

use std::collections::BTreeSet;
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use support::{FixtureBook, assert_success, files_below, one_build_at_a_time};

/// The task sheet: two tasks, given data and a scaffold, with the first task's solution.
const SHEET: &str = r##"# Task sheet

## Task 1: a product

Compute the product of the given factors and check it.

```rust,symlab
let first: i64 = 7919;
let second: i64 = 13;
let mut given = Table::new(["given quantity", "value"]);
given.row([cell("first factor"), cell(first)]);
given.row([cell("second factor"), cell(second)]);
given.caption("the given factors");
show!(given);
show!(Figure::from_svg(r#"<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20"><rect width="40" height="20" fill="teal"/></svg>"#).caption("the given setup"));
```

A scaffold to complete:

```rust,symlab,no_run
let product_of_the_factors: i64 = todo!("multiply the factors");
```

```rust,symlab,solution
let product = first * second;
println!("product = {product}");
show!(Figure::from_svg(r#"<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20"><circle cx="10" cy="10" r="8" fill="orange"/></svg>"#).caption("the computed response"));
```

::: solution
Multiplying digit by digit gives $p = 102947$, and the check below confirms it.

```rust,symlab
let doubled = 2 * product;
println!("twice the product is {doubled}");
```
:::

```rust,symlab
assert!(product > first, "the product exceeds its first factor");
```

## Task 2: a sum

Add the two given factors.
"##;

/// What the handout must keep: task text, given data, the given figure and the scaffold.
const TASK: &[&str] = &[
    "Task 1: a product",
    "Compute the product of the given factors",
    "first factor",
    "7919",
    "the given factors",
    "the given setup",
    "A scaffold to complete",
    "multiply the factors",
    "Task 2: a sum",
    "Add the two given factors",
];

/// What the handout must not hold: solution code, results, prose, math and figures.
const SOLUTION: &[&str] = &[
    "first * second",
    "102947",
    "205894",
    "twice the product",
    "Multiplying digit by digit",
    "the computed response",
    "Solution",
];

fn build(book: &FixtureBook, arguments: &[&str], site_url: &str) -> Output {
    let _guard = one_build_at_a_time();
    book.command("build")
        .args(arguments)
        .env("MDBOOK_OUTPUT__HTML__SITE_URL", site_url)
        .env_remove("SYMLAB_PDF_DATE")
        .output()
        .unwrap()
}

/// Every file of a site as text (HTML, the search index, scripts), with its path.
fn site_texts(site: &Path) -> Vec<(PathBuf, String)> {
    files_below(site)
        .into_iter()
        .filter_map(|relative| {
            let bytes = std::fs::read(site.join(&relative)).ok()?;
            Some((relative, String::from_utf8(bytes).ok()?))
        })
        .collect()
}

/// The PDF's text as poppler reads it, with line breaks joined.
fn pdf_text(pdf: &Path) -> String {
    let output = Command::new("pdftotext")
        .arg(pdf)
        .arg("-")
        .output()
        .unwrap_or_else(|error| {
            panic!("pdftotext cannot be run ({error}); install Debian's poppler-utils")
        });
    assert!(
        output.status.success(),
        "pdftotext failed on {}",
        pdf.display()
    );
    // Lines end where the typesetter broke them, words too (a hyphen at the line's end): join
    // both, so that a phrase is found wherever its line breaks fell.
    let text = String::from_utf8(output.stdout).unwrap().replace("-\n", "");
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn the_handout_keeps_the_task_leaks_no_solution_and_both_sites_work_under_a_sub_path() {
    let book = FixtureBook::copy();
    book.write_chapter("sheet.md", SHEET);
    book.add_to_summary("[Task sheet](sheet.md)");

    assert_success(&build(&book, &[], "/course/"));
    assert_eq!(book.status_of("sheet.md"), "ran");
    assert_success(&build(&book, &["--handout"], "/course/handout/"));
    // One cache serves both: the handout ran nothing.
    assert!(
        book.statuses()
            .iter()
            .all(|(_, status)| status == "cached" || status == "no_blocks"),
        "{:?}",
        book.statuses()
    );

    let full_site = book.root().join("target/book/html");
    let handout_site = book.root().join("target/book/handout/html");
    let full_page = std::fs::read_to_string(full_site.join("sheet.html")).unwrap();
    let handout_page = std::fs::read_to_string(handout_site.join("sheet.html")).unwrap();
    for text in TASK.iter().chain(SOLUTION) {
        assert!(full_page.contains(text), "the full book shows {text:?}");
    }
    for text in TASK {
        assert!(handout_page.contains(text), "the handout shows {text:?}");
    }
    for (file, content) in site_texts(&handout_site) {
        for text in SOLUTION {
            assert!(
                !content.contains(text),
                "the handout's {} holds the solution's {text:?}",
                file.display()
            );
        }
    }
    assert_eq!(full_page.matches("<figure").count(), 2, "{full_page}");
    assert_eq!(handout_page.matches("<figure").count(), 1, "{handout_page}");
    assert!(!handout_page.contains("orange") && full_page.contains("orange"));
    // In its place a step of the figure counter, so later figures keep their numbers.
    assert_eq!(
        handout_page
            .matches("class=\"symlab-figure-removed\"")
            .count(),
        1
    );
    // The scaffold's code is shown, the solution's box is not even empty in the handout.
    assert!(!handout_page.contains("symlab-solution"), "{handout_page}");
    assert!(
        full_page.contains("class=\"symlab-solution\""),
        "{full_page}"
    );

    let full_pdf = pdf_text(&book.root().join("target/book/pdf/symlab-fixture.pdf"));
    let handout_pdf = pdf_text(
        &book
            .root()
            .join("target/book/handout/pdf/symlab-fixture.pdf"),
    );
    for text in TASK {
        assert!(full_pdf.contains(text), "the full PDF shows {text:?}");
        assert!(handout_pdf.contains(text), "the handout PDF shows {text:?}");
    }
    for text in SOLUTION {
        assert!(full_pdf.contains(text), "the full PDF shows {text:?}");
        assert!(
            !handout_pdf.contains(text),
            "the handout PDF holds {text:?}"
        );
    }

    let server = PrefixServer::start(&[
        ("/course/handout/", handout_site.clone()),
        ("/course/", full_site.clone()),
    ]);
    for prefix in ["/course/", "/course/handout/"] {
        let pages = server.check_every_link_from(&format!("{prefix}index.html"));
        assert!(
            pages.iter().any(|page| page.ends_with("sheet.html")),
            "{pages:?}"
        );
        // A missing page deep below the prefix gets the site's 404 page, whose links must work
        // from there: mdBook makes them absolute with `site-url`.
        let missing = format!("{prefix}no/such/chapter/page.html");
        let (status, body) = server.get(&missing);
        assert_eq!(status, 404, "{missing}");
        assert!(
            body.contains(&format!("<base href=\"{prefix}\">")),
            "the 404 page is based at {prefix}"
        );
        server.check_links_of(&missing, &body, Some(prefix));
    }
    // The server really serves only below the prefix: a site built for `/` would fetch its
    // stylesheet here and fail.
    let stylesheet = server.first_stylesheet("/course/index.html");
    let (status, _) = server.get(&format!("/{stylesheet}"));
    assert_eq!(status, 404, "/{stylesheet} is outside the prefix");

    // `symlab serve --handout` serves the handout, not the full book.
    let _guard = one_build_at_a_time();
    let port = TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let mut serving = book
        .command("serve")
        .args(["--handout", "--port", &port.to_string()])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let served = PrefixServer {
        address: std::net::SocketAddr::from(([127, 0, 0, 1], port)),
    };
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    let page = loop {
        if TcpStream::connect(served.address).is_ok() {
            let (status, body) = served.get("/sheet.html");
            if status == 200 {
                break body;
            }
        }
        assert!(
            std::time::Instant::now() < deadline,
            "symlab serve --handout did not serve /sheet.html within 300 s"
        );
        std::thread::sleep(std::time::Duration::from_millis(200));
    };
    serving.kill().unwrap();
    serving.wait().unwrap();
    assert!(page.contains("Compute the product of the given factors"));
    for text in SOLUTION {
        assert!(
            !page.contains(text),
            "symlab serve --handout serves {text:?}"
        );
    }
}

/// A static file server on localhost that serves directories under URL prefixes and answers a
/// missing file with the site's `404.html` and status 404, as static hosts do.
struct PrefixServer {
    address: std::net::SocketAddr,
}

impl PrefixServer {
    /// `mounts` is tried in order: give longer prefixes first.
    fn start(mounts: &[(&str, PathBuf)]) -> PrefixServer {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let address = listener.local_addr().unwrap();
        let mounts: Vec<(String, PathBuf)> = mounts
            .iter()
            .map(|(prefix, site)| (prefix.to_string(), site.clone()))
            .collect();
        std::thread::spawn(move || {
            for stream in listener.incoming().flatten() {
                let _ = answer(stream, &mounts);
            }
        });
        PrefixServer { address }
    }

    /// Status and body of a GET of `path`.
    fn get(&self, path: &str) -> (u16, String) {
        let mut stream = TcpStream::connect(self.address).unwrap();
        let request = format!("GET {path} HTTP/1.0\r\nHost: localhost\r\n\r\n");
        stream.write_all(request.as_bytes()).unwrap();
        let mut response = Vec::new();
        stream.read_to_end(&mut response).unwrap();
        let response = String::from_utf8_lossy(&response).into_owned();
        let (head, body) = response.split_once("\r\n\r\n").unwrap_or((&response, ""));
        let status = head
            .split_whitespace()
            .nth(1)
            .and_then(|code| code.parse().ok())
            .unwrap_or(0);
        (status, body.to_string())
    }

    /// Follows every link between the site's pages from `start`, checking that every link and
    /// resource of every page answers 200; returns the pages visited.
    fn check_every_link_from(&self, start: &str) -> BTreeSet<String> {
        let mut visited = BTreeSet::new();
        let mut queue = vec![start.to_string()];
        while let Some(page) = queue.pop() {
            if !visited.insert(page.clone()) {
                continue;
            }
            let (status, body) = self.get(&page);
            assert_eq!(status, 200, "{page}");
            for target in self.check_links_of(&page, &body, None) {
                if target.ends_with(".html") && !visited.contains(&target) {
                    queue.push(target);
                }
            }
        }
        visited
    }

    /// Checks that every local `href` and `src` of `body` (the page at `page`, with its
    /// `<base href>` when given) answers 200; returns the resolved paths.
    fn check_links_of(&self, page: &str, body: &str, base: Option<&str>) -> Vec<String> {
        let base = base.unwrap_or(page);
        let mut targets = Vec::new();
        for link in local_links(body) {
            let target = resolve(base, &link);
            let (status, _) = self.get(&target);
            assert_eq!(status, 200, "{page} links to {link}, which is {target}");
            targets.push(target);
        }
        targets
    }

    /// The first stylesheet a page links to, relative to the site's root.
    fn first_stylesheet(&self, page: &str) -> String {
        let (_, body) = self.get(page);
        local_links(&body)
            .into_iter()
            .find(|link| link.ends_with(".css"))
            .expect("the page links to a stylesheet")
    }
}

fn answer(mut stream: TcpStream, mounts: &[(String, PathBuf)]) -> std::io::Result<()> {
    // The request may arrive in pieces: read up to the blank line that ends its head.
    let mut request = Vec::new();
    let mut buffer = [0u8; 4096];
    while !request.windows(4).any(|window| window == b"\r\n\r\n") {
        let length = stream.read(&mut buffer)?;
        if length == 0 {
            break;
        }
        request.extend_from_slice(&buffer[..length]);
    }
    let request = String::from_utf8_lossy(&request);
    let path = request.split_whitespace().nth(1).unwrap_or("/");
    let path = path.split(['?', '#']).next().unwrap_or("/");
    let found = mounts.iter().find_map(|(prefix, site)| {
        let relative = path.strip_prefix(prefix.as_str())?;
        if relative.split('/').any(|part| part == "..") {
            return None;
        }
        let mut file = site.join(relative);
        if file.is_dir() {
            file = file.join("index.html");
        }
        match std::fs::read(&file) {
            Ok(body) => Some((200, body)),
            Err(_) => Some((
                404,
                std::fs::read(site.join("404.html")).unwrap_or_default(),
            )),
        }
    });
    let (status, body) = found.unwrap_or((404, b"no site here".to_vec()));
    let reason = if status == 200 { "OK" } else { "Not Found" };
    let mut response = format!(
        "HTTP/1.0 {status} {reason}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    )
    .into_bytes();
    response.extend_from_slice(&body);
    stream.write_all(&response)
}

/// The `href` and `src` values of a page that point into the site (no scheme, no fragment
/// alone, no `mailto:`), without their fragments.
fn local_links(body: &str) -> Vec<String> {
    let mut links = Vec::new();
    for attribute in ["href=\"", "src=\""] {
        for (start, _) in body.match_indices(attribute) {
            let rest = &body[start + attribute.len()..];
            let Some(end) = rest.find('"') else {
                continue;
            };
            let link = rest[..end].split('#').next().unwrap_or("");
            if link.is_empty() || link.contains(':') || link.starts_with("//") {
                continue;
            }
            links.push(link.to_string());
        }
    }
    links
}

/// `link` resolved against the URL path `base` (a page, or a directory ending in `/`).
fn resolve(base: &str, link: &str) -> String {
    let mut parts: Vec<&str> = if link.starts_with('/') {
        Vec::new()
    } else {
        let directory = &base[..base.rfind('/').map_or(0, |slash| slash + 1)];
        directory
            .split('/')
            .filter(|part| !part.is_empty())
            .collect()
    };
    for part in link.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop();
            }
            other => parts.push(other),
        }
    }
    let mut resolved = format!("/{}", parts.join("/"));
    if link.ends_with('/') && !resolved.ends_with('/') {
        resolved.push('/');
    }
    resolved
}

#[test]
fn links_resolve_like_a_browser() {
    assert_eq!(resolve("/course/a/b.html", "c.html"), "/course/a/c.html");
    assert_eq!(
        resolve("/course/a/b.html", "../css/x.css"),
        "/course/css/x.css"
    );
    assert_eq!(resolve("/course/", "index.html"), "/course/index.html");
    assert_eq!(resolve("/course/x.html", "/abs.css"), "/abs.css");
    assert_eq!(
        local_links(
            r##"<a href="x.html#f"><a href="https://e.org"><img src="i.svg"><a href="#t">"##
        ),
        vec!["x.html", "i.svg"]
    );
}

/// The lab book's handout is the lab sheet: every exercise with its task text and given data,
/// and nothing of the marked solutions, in the site and in the PDF.
#[test]
fn the_lab_books_handout_is_the_task_sheet_without_its_solutions() {
    let repository = support::repository_root();
    let build = |arguments: &[&str]| {
        let _guard = one_build_at_a_time();
        let output = Command::new(env!("CARGO_BIN_EXE_symlab"))
            .arg("build")
            .args(arguments)
            .arg("--book")
            .arg(&repository)
            .output()
            .unwrap();
        assert_success(&output);
    };
    build(&[]);
    build(&["--handout"]);
    let full_site = repository.join("target/book/html");
    let handout_site = repository.join("target/book/handout/html");
    let pdf_name = "system-analysis-with-symlab.pdf";
    let full_pdf = pdf_text(&repository.join("target/book/pdf").join(pdf_name));
    let handout_pdf = pdf_text(&repository.join("target/book/handout/pdf").join(pdf_name));

    // Task text and given data: the sheet's exercises, Table 1.2 and the sheet's self-check.
    let task = [
        "Exercise 1.2",
        "Exercise 1.3",
        "Exercise 1.4",
        "Exercise 1.5",
        "Exercise 1.6",
        "Exercise 1.8",
        "Analyze if and how many solutions exist",
        "Write a short",
        "Comment on the stability of",
        "should take the value",
        "to the time domain",
        "Determine suitable generalized coordinates",
        "Table 1.2: the parameters",
        "Maxima variable",
        "J_G1xx",
        "standard form",
    ];
    // Solution code, results, prose and the headings of the worked extras.
    let solution = [
        "Rouché",
        "is rearranged into",
        "Hilbert",
        "Equivalently",
        "omega_d",
        "Both zeros lie in the open left half-plane",
        "Largest difference between the numerical",
        "spirals into the equilibrium",
        "Transformed back",
        "damped sine",
        "W_kin_sheet",
        "relative_angle_form",
        "pendulum_on_cart",
        "Beyond the sheet",
        "Simulation from a small deflection",
    ];
    let full_pages: String = site_texts(&full_site)
        .into_iter()
        .filter(|(file, _)| {
            file.extension()
                .is_some_and(|extension| extension == "html")
        })
        .map(|(_, content)| content)
        .collect();
    for text in task.iter().chain(&solution) {
        assert!(full_pages.contains(text), "the full site shows {text:?}");
        assert!(full_pdf.contains(text), "the full PDF shows {text:?}");
    }
    let handout_pages = site_texts(&handout_site);
    for text in task {
        assert!(
            handout_pages
                .iter()
                .any(|(_, content)| content.contains(text)),
            "the handout site shows {text:?}"
        );
        assert!(handout_pdf.contains(text), "the handout PDF shows {text:?}");
    }
    for (file, content) in &handout_pages {
        for text in solution {
            assert!(
                !content.contains(text),
                "the handout's {} holds the solution's {text:?}",
                file.display()
            );
        }
    }
    for text in solution {
        assert!(
            !handout_pdf.contains(text),
            "the handout PDF holds {text:?}"
        );
    }
    // The figures of the solved exercises are gone; the given script's (the crane) stay.
    let figures = |site: &Path, page: &str| {
        std::fs::read_to_string(site.join(page))
            .unwrap()
            .matches("<figure")
            .count()
    };
    for page in [
        "ordinary-differential-equations.html",
        "double-pendulum.html",
    ] {
        assert!(figures(&full_site, page) > 0, "{page} has figures");
        assert_eq!(figures(&handout_site, page), 0, "the handout's {page}");
    }
    assert_eq!(
        figures(&handout_site, "tower-crane.html"),
        figures(&full_site, "tower-crane.html")
    );
}
