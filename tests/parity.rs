//! The native half of the wasm parity check: the digest of fixed runs must
//! equal tests/fixtures/parity.txt, which tests/web.rs checks in Chromium.
//! After an intended change of the numbers, regenerate it with
//! `PARTICLE_LAB_BLESS=1 cargo test --test parity`.

mod common;

#[test]
fn native_digest_matches_the_fixture_the_wasm_test_checks() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/parity.txt");
    let got = common::digest();
    if std::env::var_os("PARTICLE_LAB_BLESS").is_some() {
        std::fs::write(path, &got).unwrap();
    }
    let want = std::fs::read_to_string(path).expect("tests/fixtures/parity.txt (bless it once)");
    assert_eq!(
        got, want,
        "native results changed; if intended, bless the fixture"
    );
}

#[test]
fn native_md_positions_match_the_fixture_the_wasm_test_checks() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/parity_md.txt");
    let got = common::md_digest();
    if std::env::var_os("PARTICLE_LAB_BLESS").is_some() {
        std::fs::write(path, &got).unwrap();
    }
    let want = std::fs::read_to_string(path).expect("tests/fixtures/parity_md.txt (bless it once)");
    assert_eq!(
        got, want,
        "native MD positions changed; if intended, bless the fixture"
    );
}
