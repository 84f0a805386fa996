//! The course in the browser: `web` serves every stage as a WebGPU page on 127.0.0.1, and
//! `web build DIR` writes the same site as plain files that any static host can serve.
//!
//! The pages are plain JavaScript (`web/pages/*.js`, no build step) over data that the framework
//! exports ([`raystages_web`], `web/src/export.rs`): the same WGSL modules, pipeline constants, uniform bytes and
//! textures as the binaries trace.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use clap::{Arg, ArgAction, Command};
use raystages::error::{Error, Result};
use raystages::stages as list;
use raystages_web as export;

/// The files under `web/pages/` that the pages load, built into the binary: the stage pages'
/// modules (`main.js` first, which imports the rest), stage 1's page, and the index's.
const STATIC: [(&str, &str); 16] = [
    ("main.js", include_str!("../pages/main.js")),
    ("check.js", include_str!("../pages/check.js")),
    ("common.js", include_str!("../pages/common.js")),
    ("controls.js", include_str!("../pages/controls.js")),
    ("converge.js", include_str!("../pages/converge.js")),
    ("display.js", include_str!("../pages/display.js")),
    ("exercise.js", include_str!("../pages/exercise.js")),
    ("guard.js", include_str!("../pages/guard.js")),
    ("lesson.js", include_str!("../pages/lesson.js")),
    ("sky.js", include_str!("../pages/sky.js")),
    ("sums.js", include_str!("../pages/sums.js")),
    ("tracer.js", include_str!("../pages/tracer.js")),
    ("uniform.js", include_str!("../pages/uniform.js")),
    ("add.js", include_str!("../pages/add.js")),
    ("course.js", include_str!("../pages/course.js")),
    ("style.css", include_str!("../pages/style.css")),
];

const PAGE: &str = include_str!("../pages/page.html");

/// Marks a folder that `web build` wrote, so that building again may overwrite it.
const MARKER: &str = ".raystages-site";

fn main() {
    raystages::exit_on_error("web", run(std::env::args_os()));
}

fn command() -> Command {
    Command::new("web")
        .about("raystages in the browser: every stage as a WebGPU page, with the window's controls and editable shader modules")
        .long_about(
            "raystages in the browser: every stage as a WebGPU page, with the window's controls and editable shader modules.\n\n\
             With no command, serves the course on 127.0.0.1 and prints the URL to open (Chrome or Edge 113 or later, \
             or any browser with WebGPU). `web build DIR` writes the same site as plain files instead.",
        )
        .arg(
            Arg::new("port")
                .long("port")
                .value_name("PORT")
                .help("Serve on this port of 127.0.0.1 (0 picks a free one)")
                .value_parser(clap::value_parser!(u16))
                .default_value("8000"),
        )
        .subcommand(
            Command::new("build")
                .about("Write the site to DIR as plain files (relative links only, so any static host serves it)")
                .arg(
                    Arg::new("dir")
                        .value_name("DIR")
                        .help("A new or empty folder, or one an earlier `web build` wrote")
                        .required(true)
                        .value_parser(clap::value_parser!(PathBuf)),
                )
                .arg(Arg::new("quiet").long("quiet").action(ArgAction::SetTrue).help("Print nothing on success")),
        )
}

fn run(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<()> {
    let Some(matches) = raystages::cli::matches(command(), args)? else {
        return Ok(());
    };
    if let Some(build) = matches.subcommand_matches("build") {
        let dir = build.get_one::<PathBuf>("dir").expect("required");
        check_dir(dir)?;
        let files = site()?;
        write(dir, &files)?;
        if !build.get_flag("quiet") {
            println!(
                "web: wrote {} files to {}; serve the folder over HTTP and open index.html",
                files.len(),
                dir.display()
            );
        }
        return Ok(());
    }
    let port = *matches.get_one::<u16>("port").expect("has a default");
    serve(port, site()?)
}

/// The whole site, by path.
fn site() -> Result<BTreeMap<String, Vec<u8>>> {
    let mut files = BTreeMap::new();
    let mut add = |path: String, bytes: Vec<u8>| {
        files.insert(path, bytes);
    };
    for (name, text) in STATIC {
        add(name.to_string(), text.as_bytes().to_vec());
    }
    for (path, bytes) in export::shader_files() {
        add(path, bytes);
    }
    for (path, bytes) in export::add_files(list::stage1::MODULES)? {
        add(path, bytes);
    }
    add("stage1.html".into(), page(list::STAGE1, "add.js"));
    let mut previous: &[raystages::shader::Module] = &[];
    for stage in list::RAY_STAGES {
        for (path, bytes) in export::stage_files(stage, previous)? {
            add(path, bytes);
        }
        add(format!("{}.html", stage.name), page(stage.name, "main.js"));
        previous = stage.modules;
    }
    for (path, bytes) in export::sky_files()?.into_iter().chain(export::course_files()?) {
        add(path, bytes);
    }
    add("index.html".into(), index().into_bytes());
    for (path, bytes) in guide()? {
        add(path, bytes);
    }
    Ok(files)
}

fn page(stage: &str, script: &str) -> Vec<u8> {
    PAGE.replace("{{stage}}", stage)
        .replace("{{script}}", script)
        .into_bytes()
}

/// The index: a card per stage, in the lecture's order, with its snapshot and its exercises,
/// whose progress `course.js` fills in from the browser's storage, and a link to the first
/// exercise not passed.
fn index() -> String {
    use raystages::exercise::runner::Progress;
    let mut stages = vec![(list::STAGE1, raystages::add::TITLE, raystages::add::PROGRAM, None)];
    for stage in list::RAY_STAGES {
        let snapshot = raystages::check::snapshot_name(stage, stage.scenes[0].name);
        stages.push((stage.name, stage.title, stage.program, Some(snapshot)));
    }
    let lessons = raystages::exercise::all();
    let mut cards = String::new();
    for (name, title, program, snapshot) in stages {
        let image = snapshot.map_or_else(
            || "<span class=\"no-image\">a + b</span>".to_string(),
            |s| format!("<img src=\"snapshots/{s}.snap.png\" alt=\"{name}'s image\" width=\"128\" height=\"128\" loading=\"lazy\">"),
        );
        let mut exercises = String::new();
        for lesson in lessons.iter().filter(|l| l.stage == name) {
            let e = lesson.exercise;
            exercises += &format!(
                "<li data-exercise=\"{0}\"><a href=\"{name}.html?exercise={0}\">{0}</a>: {1} · <span class=\"progress\">{2}</span></li>\n",
                e.name,
                html(e.title),
                Progress::NotStarted.word()
            );
        }
        cards += &format!(
            "<li class=\"card\" data-stage=\"{name}\"><a href=\"{name}.html\">{image}</a>\n<div><h2><a href=\"{name}.html\">{name}</a>: {}</h2> \
             <span class=\"hint\">(Program {program})</span>\n<ul class=\"exercises\">\n{exercises}</ul></div></li>\n",
            html(title)
        );
    }
    let first = lessons.first().expect("the course has exercises");
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raystages</title>\n\
         <link rel=\"stylesheet\" href=\"style.css\">\n<link rel=\"icon\" href=\"data:,\">\n\
         <script type=\"module\">import {{ showIndex }} from './course.js'; showIndex();</script>\n</head>\n<body>\n\
         <header><h1>raystages</h1>: GPU ray tracing in compute shaders, stage by stage, after chapter 16 of Gordon &amp; Clevenger</header>\n\
         <main class=\"index\"><section>\n<p>Each page traces its stage on WebGPU with the same WGSL as \
         <code>cargo run --release --bin stageN</code>. Drag to orbit, scroll to zoom, and edit the modules beside the image.</p>\n\
         <p id=\"continue\"><a href=\"{0}.html?exercise={1}\">Start with the first exercise: {1}: {2} ({0})</a></p>\n\
         <ol class=\"cards\">\n{cards}</ol>\n<p><a href=\"guide/README.html\">The guide</a>, one page per stage. \
         Your progress is kept in this browser.</p>\n</section></main>\n</body>\n</html>\n",
        first.stage,
        first.exercise.name,
        html(first.exercise.title)
    )
}

/// `text` safe inside HTML.
fn html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// The guide's pages (`docs/*.md`) as HTML under `guide/`, with the snapshots they show.
fn guide() -> Result<Vec<(String, Vec<u8>)>> {
    let mut files = Vec::new();
    let read =
        |path: &Path| std::fs::read(path).map_err(|e| Error::runtime(format!("cannot read {}: {e}", path.display())));
    for entry in
        std::fs::read_dir(raystages::paths::docs()).map_err(|e| Error::runtime(format!("cannot read docs/: {e}")))?
    {
        let path = entry.map_err(|e| Error::runtime(e.to_string()))?.path();
        let Some(stem) = path
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|_| path.extension().is_some_and(|e| e == "md"))
        else {
            continue;
        };
        let markdown = String::from_utf8_lossy(&read(&path)?).into_owned();
        files.push((format!("guide/{stem}.html"), guide_page(stem, &markdown).into_bytes()));
    }
    for entry in std::fs::read_dir(raystages::paths::snapshots())
        .map_err(|e| Error::runtime(format!("cannot read snapshots/: {e}")))?
    {
        let path = entry.map_err(|e| Error::runtime(e.to_string()))?.path();
        if path.to_string_lossy().ends_with(".snap.png") {
            let name = path.file_name().expect("a file").to_string_lossy();
            files.push((format!("snapshots/{name}"), read(&path)?));
        }
    }
    Ok(files)
}

/// One guide page: its Markdown as HTML, links to other pages kept inside the site.
fn guide_page(stem: &str, markdown: &str) -> String {
    use pulldown_cmark::{Event, Options, Parser, Tag};
    let events = Parser::new_ext(markdown, Options::ENABLE_TABLES).map(|event| match event {
        Event::Start(Tag::Link {
            link_type,
            dest_url,
            title,
            id,
        }) if dest_url.ends_with(".md") && !dest_url.contains('/') => Event::Start(Tag::Link {
            link_type,
            dest_url: dest_url.replace(".md", ".html").into(),
            title,
            id,
        }),
        other => other,
    });
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, events);
    let page = if stem.starts_with("stage") {
        format!(" · <a href=\"../{stem}.html\">{stem} in the browser</a>")
    } else {
        String::new()
    };
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>raystages guide: {stem}</title>\n\
         <link rel=\"stylesheet\" href=\"../style.css\">\n<link rel=\"icon\" href=\"data:,\">\n</head>\n<body>\n<header><a href=\"../index.html\">raystages</a> · \
         <a href=\"README.html\">the guide</a>{page}</header>\n<main class=\"guide\"><article>\n{body}</article></main>\n</body>\n</html>\n"
    )
}

/// Refuses a folder that holds anything `web build` did not write, before writing anything.
fn check_dir(dir: &Path) -> Result<()> {
    if dir.is_file() {
        return Err(Error::usage(format!(
            "web build: {} is a file; give a new or empty folder",
            dir.display()
        )));
    }
    let Ok(mut entries) = std::fs::read_dir(dir) else {
        return Ok(());
    };
    if entries.next().is_some() && !dir.join(MARKER).exists() {
        return Err(Error::usage(format!(
            "web build: {} is not empty and no earlier `web build` wrote it; give a new or empty folder",
            dir.display()
        )));
    }
    Ok(())
}

fn write(dir: &Path, files: &BTreeMap<String, Vec<u8>>) -> Result<()> {
    let fail =
        |path: &Path, e: std::io::Error| Error::runtime(format!("web build: cannot write {}: {e}", path.display()));
    std::fs::create_dir_all(dir).map_err(|e| fail(dir, e))?;
    std::fs::write(
        dir.join(MARKER),
        "written by `cargo run --release --bin web -- build`\n",
    )
    .map_err(|e| fail(dir, e))?;
    for (name, bytes) in files {
        let path = dir.join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| fail(parent, e))?;
        }
        std::fs::write(&path, bytes).map_err(|e| fail(&path, e))?;
    }
    Ok(())
}

fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next() {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("json") => "application/json",
        Some("wgsl") => "text/plain; charset=utf-8",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    }
}

/// Serves `files` on 127.0.0.1 until killed.
fn serve(port: u16, files: BTreeMap<String, Vec<u8>>) -> Result<()> {
    let server = tiny_http::Server::http(("127.0.0.1", port)).map_err(|e| {
        Error::usage(format!(
            "web: cannot serve on 127.0.0.1:{port} ({e}); pick another with --port N, or --port 0 for any free one"
        ))
    })?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or_else(|| Error::runtime("web: the server has no IP address"))?;
    println!("web: the course is at http://{addr}/index.html (Ctrl-C stops it)");
    use std::io::Write;
    let _ = std::io::stdout().flush();
    // A few threads, so that one slow client cannot hold up the page's other requests.
    let files = std::sync::Arc::new(files);
    let server = std::sync::Arc::new(server);
    let workers: Vec<_> = (0..4)
        .map(|_| {
            let (server, files) = (std::sync::Arc::clone(&server), std::sync::Arc::clone(&files));
            std::thread::spawn(move || answer(&server, &files))
        })
        .collect();
    for worker in workers {
        let _ = worker.join();
    }
    Ok(())
}

/// Answers requests for `files` until the server stops.
fn answer(server: &tiny_http::Server, files: &BTreeMap<String, Vec<u8>>) {
    for request in server.incoming_requests() {
        let url = request.url().split(['?', '#']).next().unwrap_or("/");
        let path = match url.trim_start_matches('/') {
            "" => "index.html",
            p => p,
        };
        let response = match files.get(path) {
            Some(bytes) => {
                let header = tiny_http::Header::from_bytes("Content-Type", content_type(path)).expect("a valid header");
                let no_cache = tiny_http::Header::from_bytes("Cache-Control", "no-store").expect("a valid header");
                tiny_http::Response::from_data(bytes.clone())
                    .with_header(header)
                    .with_header(no_cache)
            }
            None => tiny_http::Response::from_data(format!("{path}: no such page in raystages\n").into_bytes())
                .with_status_code(404),
        };
        // A browser that went away mid-response is no reason to stop serving.
        let _ = request.respond(response);
    }
}
