//! Driving Chromium through the DevTools protocol: the `web` binary serving the site, a
//! headless browser with WebGPU, and one page per tab with what its console said. Shared by the
//! browser tests and the browser benchmark.

use std::ffi::OsStr;
use std::io::BufRead;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use base64::Engine;
use headless_chrome::protocol::cdp::Input::{DispatchMouseEvent, DispatchMouseEventTypeOption, MouseButton};
use headless_chrome::protocol::cdp::types::Event;
use headless_chrome::protocol::cdp::{Log, Runtime};
use headless_chrome::{Browser, LaunchOptions, Tab};
use image::RgbaImage;

/// The server and the browser, started once for the test binary.
pub struct Session {
    server: Child,
    pub url: String,
    browser: Browser,
}

impl Session {
    /// Serves the site with the `web` binary on a free port, and starts `browser` headless with
    /// WebGPU.
    pub fn start(browser: PathBuf) -> Session {
        let mut server = Command::new(env!("CARGO_BIN_EXE_web"))
            .args(["--port", "0"])
            .stdout(Stdio::piped())
            .spawn()
            .expect("the web binary starts");
        let mut line = String::new();
        std::io::BufReader::new(server.stdout.take().expect("piped"))
            .read_line(&mut line)
            .expect("the web binary prints its URL");
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://127.0.0.1:"))
            .unwrap_or_else(|| panic!("no URL in {line:?}"))
            .trim_end_matches("index.html")
            .to_string();
        let browser = Browser::new(
            LaunchOptions::default_builder()
                .path(Some(browser))
                .headless(false)
                .sandbox(false)
                .enable_gpu(true)
                .window_size(Some((1400, 1000)))
                .idle_browser_timeout(Duration::from_secs(600))
                // Only what the pages need: headless_chrome's defaults include the in-process
                // network service, under which the first page's fetches sometimes never
                // completed here while the machine was busy.
                .disable_default_args(true)
                .args(vec![
                    OsStr::new("--headless=new"),
                    OsStr::new("--enable-unsafe-webgpu"),
                    OsStr::new("--disable-dev-shm-usage"),
                ])
                .build()
                .expect("launch options"),
        )
        .expect("chromium starts");
        Session { server, url, browser }
    }

    /// Whether this browser's WebGPU finds an adapter, asked on the site's index page (a secure
    /// context) in a second or so, as the pages ask it.
    pub fn has_adapter(&self) -> bool {
        let tab = self.browser.new_tab().expect("a new tab");
        tab.set_default_timeout(Duration::from_secs(30));
        // Parsed is enough, and polled for: `wait_until_navigated` waits for the network to go
        // idle, which a request that headless Chromium stalls on a busy machine (see
        // common.js's fetchOk) holds off, here one of the index's images.
        let index = format!("{}index.html", self.url);
        tab.navigate_to(&index).expect("navigates to the index page");
        let start = Instant::now();
        let loaded = format!("location.href.startsWith({index:?}) && document.readyState !== 'loading'");
        while tab.evaluate(&loaded, false).ok().and_then(|r| r.value) != Some(serde_json::Value::Bool(true)) {
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "the index page was not parsed in a minute"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let found = tab
            .evaluate(
                "(async () => !!(navigator.gpu && await navigator.gpu.requestAdapter()))()",
                true,
            )
            .expect("asks for an adapter");
        let _ = tab.close(true);
        found.value == Some(serde_json::Value::Bool(true))
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}

/// The browser to drive: `RAYSTAGES_CHROMIUM`, or chromium (or Chrome) on PATH.
pub fn chromium() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("RAYSTAGES_CHROMIUM") {
        return Some(PathBuf::from(path));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| ["chromium", "chromium-browser", "google-chrome"].map(|b| dir.join(b)))
        .find(|p| p.is_file())
}

/// One page in a tab of its own, with what its console said.
pub struct Page {
    tab: Arc<Tab>,
    console: Arc<Mutex<Vec<String>>>,
}

impl Page {
    /// `path` as the tests drive it, a frame at a time: the page traces each view once
    /// (`converge=1`) unless the path asks for more.
    pub fn open(session: &Session, path: &str) -> Page {
        let path = &if path.contains("converge=") {
            path.to_string()
        } else {
            format!("{path}{}converge=1", if path.contains('?') { '&' } else { '?' })
        };
        let tab = session.browser.new_tab().expect("a new tab");
        tab.set_default_timeout(Duration::from_secs(120));
        let console = Arc::new(Mutex::new(Vec::new()));
        let said = Arc::clone(&console);
        tab.add_event_listener(Arc::new(move |event: &Event| {
            let line = match event {
                Event::RuntimeConsoleAPICalled(e)
                    if matches!(
                        e.params.Type,
                        Runtime::ConsoleAPICalledEventTypeOption::Error
                            | Runtime::ConsoleAPICalledEventTypeOption::Warning
                    ) =>
                {
                    let args: Vec<String> = e
                        .params
                        .args
                        .iter()
                        .map(|a| {
                            a.value
                                .as_ref()
                                .map(|v| v.to_string())
                                .or_else(|| a.description.clone())
                                .unwrap_or_default()
                        })
                        .collect();
                    format!("console.{:?}: {}", e.params.Type, args.join(" "))
                }
                Event::RuntimeExceptionThrown(e) => format!("exception: {:?}", e.params.exception_details.exception),
                Event::LogEntryAdded(e)
                    if matches!(
                        e.params.entry.level,
                        Log::LogEntryLevel::Error | Log::LogEntryLevel::Warning
                    ) =>
                {
                    format!("log.{:?}: {}", e.params.entry.level, e.params.entry.text)
                }
                _ => return,
            };
            said.lock().expect("console").push(line);
        }))
        .expect("a console listener");
        tab.enable_runtime().expect("Runtime.enable");
        tab.enable_log().expect("Log.enable");
        tab.navigate_to(&format!("{}{path}", session.url)).expect("navigates");
        let page = Page { tab, console };
        // A busy machine's headless Chromium was seen to stall the fetch of a module script,
        // which the page's own `fetchOk` cannot ask again: a page whose script has not started
        // in 20 s is loaded once more, and said so.
        if !page.becomes("document.body?.dataset.step !== undefined", Duration::from_secs(20)) {
            println!("{path}: its script had not started in 20 s; loaded again");
            page.tab.reload(true, None).expect("reloads");
        }
        page.wait_until("document.body && document.body.dataset.ready === 'yes'", path);
        let refetched = page.eval("JSON.stringify(raystages.page.refetched ?? [])");
        if refetched.as_str().is_some_and(|r| r != "[]") {
            println!(
                "{path}: asked the server again for {}",
                refetched.as_str().unwrap_or_default()
            );
        }
        page
    }

    pub fn eval(&self, js: &str) -> serde_json::Value {
        let result = self.tab.evaluate(js, true).unwrap_or_else(|e| panic!("{js}: {e}"));
        result.value.unwrap_or(serde_json::Value::Null)
    }

    /// Whether `condition` holds within `limit`.
    fn becomes(&self, condition: &str, limit: Duration) -> bool {
        let start = Instant::now();
        while self.eval(condition) != serde_json::Value::Bool(true) {
            if start.elapsed() >= limit {
                return false;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        true
    }

    pub fn wait_until(&self, condition: &str, what: &str) {
        let start = Instant::now();
        while self.eval(condition) != serde_json::Value::Bool(true) {
            let error = self.eval("document.getElementById('error')?.textContent ?? ''");
            let step = self.eval("`${document.readyState}, ${document.body?.dataset.step}`");
            assert!(
                start.elapsed() < Duration::from_secs(120),
                "{what}: not ready after two minutes ({step}); the page says {error}; console: {:?}",
                self.console()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Frames traced so far, after any in progress.
    pub fn idle(&self) -> u64 {
        self.eval("raystages.idle()").as_u64().expect("a frame count")
    }

    /// The traced image (the storage texture), read back.
    pub fn image(&self) -> RgbaImage {
        self.rgba("raystages.pixels()")
    }

    /// An image the page hands over as base64 RGBA, at the pages' size.
    pub fn rgba(&self, js: &str) -> RgbaImage {
        let options = raystages::RenderOptions::default();
        RgbaImage::from_raw(options.width, options.height, self.bytes(js)).expect("an RGBA image of the page's size")
    }

    pub fn key(&self, key: &str) {
        self.tab.press_key(key).unwrap_or_else(|e| panic!("key {key}: {e}"));
    }

    /// A drag across the canvas with the left button, `dx` pixels right.
    pub fn drag(&self, dx: f64) {
        let (x, y) = (200.0, 200.0);
        let [left, top] = self.canvas_origin();
        let event = |kind, x: f64, buttons| DispatchMouseEvent {
            Type: kind,
            x: left + x,
            y: top + y,
            modifiers: None,
            timestamp: None,
            button: Some(MouseButton::Left),
            buttons: Some(buttons),
            click_count: Some(1),
            force: None,
            tangential_pressure: None,
            tilt_x: None,
            tilt_y: None,
            twist: None,
            delta_x: None,
            delta_y: None,
            pointer_Type: None,
        };
        self.tab
            .call_method(event(DispatchMouseEventTypeOption::MousePressed, x, 1))
            .expect("press");
        self.tab
            .call_method(event(DispatchMouseEventTypeOption::MouseMoved, x + dx, 1))
            .expect("move");
        self.tab
            .call_method(event(DispatchMouseEventTypeOption::MouseReleased, x + dx, 0))
            .expect("release");
    }

    /// Where the canvas's top left corner is in the page, for mouse events over it.
    fn canvas_origin(&self) -> [f64; 2] {
        let rect = self.eval(
            "(() => { const r = document.getElementById('image').getBoundingClientRect(); return JSON.stringify([r.left, r.top]); })()",
        );
        serde_json::from_str(rect.as_str().expect("JSON")).expect("two numbers")
    }

    /// One turn of the mouse wheel over the canvas: `delta_y` pixels, negative away from the
    /// user (zooming in).
    pub fn wheel(&self, delta_y: f64) {
        let [left, top] = self.canvas_origin();
        self.tab
            .call_method(DispatchMouseEvent {
                Type: DispatchMouseEventTypeOption::MouseWheel,
                x: left + 200.0,
                y: top + 200.0,
                modifiers: None,
                timestamp: None,
                button: None,
                buttons: None,
                click_count: None,
                force: None,
                tangential_pressure: None,
                tilt_x: None,
                tilt_y: None,
                twist: None,
                delta_x: Some(0.0),
                delta_y: Some(delta_y),
                pointer_Type: None,
            })
            .expect("wheel");
    }

    /// Bytes the page hands over as base64 (`raystages.pixels()` and the like).
    pub fn bytes(&self, js: &str) -> Vec<u8> {
        self.idle();
        let encoded = self.eval(js);
        base64::engine::general_purpose::STANDARD
            .decode(encoded.as_str().unwrap_or_else(|| panic!("{js} gave no base64")))
            .expect("valid base64")
    }

    /// Replaces a module's text in its editor, as typing would.
    pub fn edit(&self, module: &str, text: &str) {
        let js = format!(
            "(() => {{ const a = document.querySelector('textarea[data-module={module}]'); a.value = {}; a.dispatchEvent(new Event('input')); }})()",
            serde_json::to_string(text).expect("a string")
        );
        self.eval(&js);
    }

    pub fn module_text(&self, module: &str) -> String {
        self.eval(&format!(
            "document.querySelector('textarea[data-module={module}]').value"
        ))
        .as_str()
        .expect("a textarea")
        .to_string()
    }

    pub fn error(&self) -> String {
        self.eval("document.getElementById('error').textContent")
            .as_str()
            .unwrap_or_default()
            .to_string()
    }

    pub fn console(&self) -> Vec<String> {
        self.console.lock().expect("console").clone()
    }

    pub fn assert_console_clean(&self, what: &str) {
        assert_eq!(
            self.console(),
            Vec::<String>::new(),
            "{what}: the console has errors or warnings"
        );
    }
}

impl Drop for Page {
    fn drop(&mut self) {
        let _ = self.tab.close(false);
    }
}

impl Page {
    /// The page as the browser shows it, as a PNG.
    pub fn screenshot(&self) -> Vec<u8> {
        use headless_chrome::protocol::cdp::Page::CaptureScreenshotFormatOption;
        self.tab
            .capture_screenshot(CaptureScreenshotFormatOption::Png, None, None, true)
            .expect("a screenshot")
    }
}
