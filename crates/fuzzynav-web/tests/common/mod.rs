//! Helpers shared by the step API's wasm tests (`mod common;` in each):
//! reading JS objects and the message of a thrown JS `Error`.

#![allow(dead_code)] // each test file uses its own subset

use js_sys::Reflect;
use wasm_bindgen::{JsCast, JsValue};

/// `v[key]`.
pub fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).expect("object")
}

/// `v[key] = value`.
pub fn set(v: &JsValue, key: &str, value: JsValue) {
    Reflect::set(v, &JsValue::from_str(key), &value).expect("object");
}

/// `v[key]`, which must be a number.
pub fn num(v: &JsValue, key: &str) -> f64 {
    get(v, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

/// Message of a thrown JS `Error`.
pub fn message(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    let err: js_sys::Error = v.dyn_into().expect("a JS Error");
    err.message().into()
}
