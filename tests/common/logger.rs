// The logger that the in-process test importers hand the FMU, and the GUID
// they instantiate with: included by tests/common/mod.rs and fuzz/harness.rs
// (each brings the imports: RefCell, CStr, CString, c_void, the fmi2 types,
// ExportedModel and Model).

/// What the logger saw: (instance name, status, category, message).
#[derive(Default)]
pub struct Log {
    pub entries: RefCell<Vec<(String, fmi2Status, String, String)>>,
}

// Not every includer reads the log through all of these.
#[allow(dead_code)]
impl Log {
    pub fn messages(&self) -> Vec<String> {
        self.entries.borrow().iter().map(|e| e.3.clone()).collect()
    }

    pub fn last(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }

    pub fn clear(&self) {
        self.entries.borrow_mut().clear();
    }
}

/// Receives `(env, name, status, category, "%s", message)`. Declared with the
/// one variadic argument the FMU passes; on x86-64 and AArch64 Linux a
/// variadic call reaches such a function intact.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    let text = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert!(!name.is_null() && !category.is_null() && !message.is_null());
    assert_eq!(text(format), "%s", "the message must be passed through a %s format");
    let log = unsafe { &*(env as *const Log) };
    log.entries
        .borrow_mut()
        .push((text(name), status, text(category), text(message)));
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Exact =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    // SAFETY: see `record`.
    let logger = unsafe { std::mem::transmute::<Exact, unsafe extern "C" fn(_, _, _, _, _, ...)>(record) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

pub fn guid() -> CString {
    CString::new(ExportedModel::guid()).unwrap()
}

