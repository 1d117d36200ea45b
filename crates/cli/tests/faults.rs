//! Faults and the published site: builds killed at random points, damaged cache entries, two
//! builds at once, byte-identical outputs, and a headless Chromium load of the site with the
//! network switched off.
//!
//! Every test runs the real `symlab` binary on a copy of the fixture book.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use support::{
    FixtureBook, Seeded, assert_failure, assert_success, directory_contents, files_below,
    one_build_at_a_time,
};

/// The cache entry of the fixture's `shared-state.md`.
fn shared_state_entry(book: &FixtureBook) -> PathBuf {
    support::entry_starting_with(
        &book.root().join("target/symlab/cache"),
        "chapter-shared-state-",
    )
}

#[test]
fn a_damaged_cache_entry_is_detected_and_rebuilt() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let page = book.page("shared-state.html");
    let entry = shared_state_entry(&book);
    let intact = std::fs::read(&entry).unwrap();

    let damages: [(&str, Vec<u8>); 4] = [
        ("truncated", intact[..intact.len() / 2].to_vec()),
        ("empty", Vec::new()),
        ("not UTF-8", vec![0xff, 0xfe, 0x00, 0x80]),
        (
            // Valid JSON with the right key whose payload no longer matches its digest: the
            // outputs say 43 where the block computes 42.
            "tampered",
            {
                let mut entry: serde_json::Value = serde_json::from_slice(&intact).unwrap();
                let payload = entry["payload"].as_str().unwrap().replace("42", "43");
                entry["payload"] = payload.into();
                serde_json::to_vec(&entry).unwrap()
            },
        ),
    ];
    for (damage, bytes) in damages {
        assert_ne!(bytes, intact, "{damage}: the entry really changed");
        std::fs::write(&entry, &bytes).unwrap();
        assert_success(&book.symlab("build"));
        assert_eq!(
            book.status_of("shared-state.md"),
            "ran",
            "{damage}: the entry is not used"
        );
        assert_eq!(
            book.page("shared-state.html"),
            page,
            "{damage}: the page is rebuilt"
        );
        assert_eq!(
            std::fs::read(&entry).unwrap(),
            intact,
            "{damage}: the entry is rewritten whole"
        );
    }
    assert_success(&book.symlab("build"));
    assert_eq!(book.status_of("shared-state.md"), "cached");
}

#[test]
fn two_books_sharing_a_build_directory_run_their_own_programs() {
    // Both copies compile in the same chapter build directory, with a chapter of the same
    // name. Cargo leaves the executable of a fresh package where the other book's build put
    // its own, so the package names carry a tag of the book's location.
    let chapter = |text: &str| {
        format!("# Shared state\n\n```rust,symlab\nprintln!(\"this is {text}\");\n```\n")
    };
    let first = FixtureBook::copy();
    let second = FixtureBook::copy();
    first.write_chapter("shared-state.md", &chapter("the first book"));
    second.write_chapter("shared-state.md", &chapter("the second book"));
    assert_success(&first.symlab("build"));
    assert_success(&second.symlab("build"));
    // The first book's chapter is fresh for cargo; without its cache entry it runs again.
    std::fs::remove_dir_all(first.root().join("target/symlab/cache")).unwrap();
    assert_success(&first.symlab("build"));
    assert_eq!(first.status_of("shared-state.md"), "ran");
    assert!(
        first
            .page("shared-state.html")
            .contains("this is the first book")
    );
    assert!(
        second
            .page("shared-state.html")
            .contains("this is the second book")
    );
}

/// The site is complete: exactly the files of `expected`, each page a finished HTML page.
fn assert_complete_site(site: &Path, expected: &[PathBuf], context: &str) {
    assert_eq!(files_below(site), expected, "{context}: the site's files");
    for relative in expected {
        if relative
            .extension()
            .is_some_and(|extension| extension == "html")
        {
            let page = std::fs::read_to_string(site.join(relative)).unwrap();
            assert!(
                page.trim_end().ends_with("</html>"),
                "{context}: {} is cut short",
                relative.display()
            );
        }
    }
}

fn counter_chapter(value: u64) -> String {
    format!(
        "# Counter\n\n```rust,symlab\nlet counter = {value};\nprintln!(\"counter value {{counter}}\");\n```\n"
    )
}

#[test]
fn a_build_killed_at_random_points_leaves_a_complete_site_and_a_usable_cache() {
    let seed = std::env::var("SYMLAB_KILL_SEED")
        .ok()
        .and_then(|seed| seed.parse().ok())
        .unwrap_or(0x5eed_2026);
    println!("kill points from seed {seed} (set SYMLAB_KILL_SEED to repeat another run)");
    let mut random = Seeded::new(seed);
    let book = FixtureBook::copy();
    book.write_chapter("counter.md", &counter_chapter(0));
    book.add_to_summary("[Counter](counter.md)");
    let _guard = one_build_at_a_time();
    let build = || book.command("build").output().unwrap();
    assert_success(&build());
    let expected = files_below(&book.site());
    let shared_state = book.page("shared-state.html");

    // How long a build that recompiles and reruns one chapter takes: kill points are spread
    // over that (compile, run, render and swap all fall inside it).
    book.write_chapter("counter.md", &counter_chapter(1));
    let started = Instant::now();
    assert_success(&build());
    let rebuild = started.elapsed();

    let site = book.site();
    let previous = site.with_file_name(".html-previous");
    for round in 0..5u64 {
        book.write_chapter("counter.md", &counter_chapter(100 + round));
        let kill_after = Duration::from_millis(random.below(rebuild.as_millis() as u64 + 1));
        let mut child = book.spawn("build");
        std::thread::sleep(kill_after);
        let _ = child.kill();
        let _ = child.wait();
        let context = format!("round {round}, killed after {kill_after:?}");
        println!(
            "{context} of a {rebuild:?} rebuild: site {}",
            if site.exists() {
                "in place"
            } else {
                "aside, to be restored"
            }
        );
        // Either the site is in place, or the swap was cut between its two renames and the
        // old site waits beside it for the next build to put it back.
        if site.exists() {
            assert_complete_site(&site, &expected, &context);
        } else {
            assert_complete_site(&previous, &expected, &context);
        }
    }
    book.write_chapter("counter.md", &counter_chapter(7));
    assert_success(&build());
    assert_complete_site(&site, &expected, "after the kills");
    assert!(book.page("counter.html").contains("counter value 7"));
    assert_eq!(book.page("shared-state.html"), shared_state);
    assert!(!previous.exists() && !site.with_file_name(".html-staging").exists());
    // Every cache entry left behind is either valid or ignored: an unchanged book is now
    // served from the cache entirely, with the same pages.
    assert_success(&build());
    assert!(
        book.statuses()
            .iter()
            .all(|(_, status)| status == "cached" || status == "no_blocks"),
        "{:?}",
        book.statuses()
    );
    assert!(book.page("counter.html").contains("counter value 7"));
}

#[test]
fn a_swap_cut_between_its_renames_is_repaired_even_by_a_failing_build() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let site = book.site();
    let before = directory_contents(&site);
    // The state a build killed between "old site aside" and "new site in" leaves.
    let previous = site.with_file_name(".html-previous");
    let staging = site.with_file_name(".html-staging");
    std::fs::rename(&site, &previous).unwrap();
    std::fs::create_dir_all(&staging).unwrap();
    std::fs::write(staging.join("index.html"), "<html><body>half").unwrap();

    let chapter = book.root().join("book/shared-state.md");
    let source = std::fs::read_to_string(&chapter).unwrap();
    book.write_chapter(
        "shared-state.md",
        "# Shared state\n\n```rust,symlab\nassert!(false, \"broken on purpose\");\n```\n",
    );
    assert!(assert_failure(&book.symlab("build")).contains("broken on purpose"));
    assert_eq!(
        directory_contents(&site),
        before,
        "the old site is back, unchanged"
    );

    std::fs::write(&chapter, source).unwrap();
    assert_success(&book.symlab("build"));
    assert_eq!(directory_contents(&site), before);
    assert!(!previous.exists() && !staging.exists(), "no leftovers");
}

#[test]
fn two_builds_of_one_book_at_once_take_turns() {
    let book = FixtureBook::copy();
    book.write_chapter(
        "slow.md",
        "# Slow\n\n```rust,symlab\nstd::thread::sleep(std::time::Duration::from_secs(3));\nprintln!(\"slow block done\");\n```\n",
    );
    book.add_to_summary("[Slow](slow.md)");
    let _guard = one_build_at_a_time();
    let first = book.spawn("build");
    // The first build creates and locks the lock file as it starts; it then compiles and
    // runs a block that sleeps for 3 s, so the second one starts well inside it.
    let lock = book.root().join("target/symlab.lock");
    let deadline = Instant::now() + Duration::from_secs(60);
    while !lock.exists() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(lock.exists(), "the first build took the lock");
    std::thread::sleep(Duration::from_millis(500));
    let second = book.spawn("build");
    let first = first.wait_with_output().unwrap();
    let second = second.wait_with_output().unwrap();
    assert_success(&first);
    assert_success(&second);
    assert!(
        support::stderr(&second).contains("waiting for another build of this book to finish"),
        "the second build waited: {}",
        support::stderr(&second)
    );
    assert!(book.page("slow.html").contains("slow block done"));
    // The second build found the first one's cache entries whole.
    assert_eq!(book.status_of("slow.md"), "cached");
    let output = book.command("build").output().unwrap();
    assert_success(&output);
    assert!(
        book.statuses()
            .iter()
            .all(|(_, status)| status == "cached" || status == "no_blocks")
    );
}

/// Every output of every renderer below `target/book`: the HTML site and the PDF in
/// `target/book/pdf/`; dot-directories are the swap's own.
fn all_outputs(book: &FixtureBook) -> Vec<(PathBuf, Vec<u8>)> {
    let outputs = book.root().join("target/book");
    let mut contents = Vec::new();
    for entry in std::fs::read_dir(&outputs).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with('.') || !path.is_dir() {
            continue;
        }
        for (relative, bytes) in directory_contents(&path) {
            contents.push((Path::new(&name).join(relative), bytes));
        }
    }
    contents.sort();
    contents
}

#[test]
fn two_builds_of_the_same_sources_give_byte_identical_outputs() {
    let book = FixtureBook::copy();
    // A fixed date, for outputs that carry one (the PDF's creation date).
    let build = || {
        let _guard = one_build_at_a_time();
        book.command("build")
            .env("SOURCE_DATE_EPOCH", "1700000000")
            .output()
            .unwrap()
    };
    assert_success(&build());
    let first = all_outputs(&book);
    assert!(first.iter().any(|(path, _)| path.starts_with("html")));
    std::fs::remove_dir_all(book.root().join("target/symlab/cache")).unwrap();
    std::fs::remove_dir_all(book.root().join("target/book")).unwrap();
    assert_success(&build());
    assert!(book.statuses().iter().any(|(_, status)| status == "ran"));
    let second = all_outputs(&book);
    assert_eq!(
        first.iter().map(|(path, _)| path).collect::<Vec<_>>(),
        second.iter().map(|(path, _)| path).collect::<Vec<_>>()
    );
    for ((path, one), (_, other)) in first.iter().zip(&second) {
        assert!(
            one == other,
            "{} differs between the builds",
            path.display()
        );
    }
}

/// The Chromium binary, if one is installed.
fn chromium() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|name| {
            let output = Command::new("sh")
                .arg("-c")
                .arg(format!("command -v {name}"))
                .output()
                .ok()?;
            let path = String::from_utf8_lossy(&output.stdout).trim().to_string();
            (output.status.success() && !path.is_empty()).then(|| PathBuf::from(path))
        })
}

/// The URLs of the requests a page started itself (Chromium's own background requests have
/// no origin as initiator), from a Chromium net log.
fn page_requests(net_log: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(net_log).unwrap();
    // A net log cut off at exit lacks its closing brackets.
    let log: serde_json::Value = serde_json::from_str(&text)
        .or_else(|_| serde_json::from_str(&format!("{}]}}", text.trim_end().trim_end_matches(','))))
        .unwrap_or_else(|error| {
            panic!("the net log {} does not parse: {error}", net_log.display())
        });
    let mut urls = Vec::new();
    for event in log["events"].as_array().into_iter().flatten() {
        let parameters = &event["params"];
        if let (Some(url), Some(initiator)) =
            (parameters["url"].as_str(), parameters["initiator"].as_str())
            && initiator != "not an origin"
            && !urls.iter().any(|known| known == url)
        {
            urls.push(url.to_string());
        }
    }
    urls
}

#[test]
fn the_site_loads_in_headless_chromium_without_network_requests_or_console_messages() {
    let Some(chromium) = chromium() else {
        println!("skipped: Chromium is not installed (scripts/install-test-tools installs it)");
        eprintln!("skipped: Chromium is not installed (scripts/install-test-tools installs it)");
        return;
    };
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let site = book.site();
    let profile = tempfile::tempdir().unwrap();
    let mut pages = 0;
    for relative in files_below(&site) {
        if relative
            .extension()
            .is_none_or(|extension| extension != "html")
        {
            continue;
        }
        let page = site.join(&relative);
        let net_log = profile.path().join(format!("net-{pages}.json"));
        let output = Command::new(&chromium)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-extensions",
                // No network: every host resolves to nothing and every proxy is a dead port.
                "--host-resolver-rules=MAP * ~NOTFOUND",
                "--proxy-server=127.0.0.1:9",
                "--proxy-bypass-list=<-loopback>",
                "--enable-logging=stderr",
                "--v=0",
                "--virtual-time-budget=3000",
                "--dump-dom",
            ])
            .arg(format!(
                "--user-data-dir={}",
                profile.path().join("profile").display()
            ))
            .arg(format!("--log-net-log={}", net_log.display()))
            .arg(format!("file://{}", page.display()))
            .output()
            .unwrap();
        let log = support::stderr(&output);
        let dom = String::from_utf8_lossy(&output.stdout);
        assert!(
            output.status.success() && dom.contains("</html>"),
            "{} did not load:\n{log}",
            relative.display()
        );
        let console: Vec<&str> = log
            .lines()
            .filter(|line| line.contains(":CONSOLE"))
            .collect();
        assert!(
            console.is_empty(),
            "{} writes to the console:\n{}",
            relative.display(),
            console.join("\n")
        );
        let external: Vec<String> = page_requests(&net_log)
            .into_iter()
            .filter(|url| !url.starts_with("file:") && !url.starts_with("data:"))
            .collect();
        assert!(
            external.is_empty(),
            "{} requests {external:?}",
            relative.display()
        );
        pages += 1;
    }
    assert!(pages >= 4, "every page was loaded ({pages})");
}
