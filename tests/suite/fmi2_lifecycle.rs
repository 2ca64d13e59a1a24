//! Instance lifecycle through the C API, in a test binary of its own: freeing an instance and
//! then calling it must be recognised (the address is not dereferenced). Alone in its process so
//! that no concurrently running test can be handed the freed address.

use crate::fmu_host;

use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use fmu_host::{Api, Host, cdylib_path};

#[test]
fn instance_free_functions_and_freeing() {
    let api = Api::load(&cdylib_path());
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((api.fmi2GetVersion)())
                .to_str()
                .unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr((api.fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
    for s in [false, true] {
        let mut h = Host::new(&api, ModelKind::BearingElement, "lifecycle");
        if s {
            h.initialize();
        }
        let c = h.c;
        h.free();
        // a freed instance is recognised, not dereferenced
        let vr = [1u32];
        let mut v = [0.0];
        assert_eq!(
            unsafe { (api.fmi2GetReal)(c, vr.as_ptr(), 1, v.as_mut_ptr()) },
            fmi2Status::fmi2Error
        );
        unsafe { (api.fmi2FreeInstance)(c) };
    }
}
