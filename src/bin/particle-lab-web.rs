//! The browser entry point that Trunk builds: wasm-bindgen runs `main`
//! when the module loads, and it mounts the page. Natively it says where
//! the app is.

#[cfg(target_arch = "wasm32")]
fn main() {
    particle_lab::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "particle-lab-web is the browser app: run scripts/serve and open http://127.0.0.1:8080"
    );
}
