// navbake_sketch.rs: the Rust extern block of docs/c-api.md, compiled with rustc and run by the
// ctest c_api.bindings.rust (when rustc is found): loads a .nav, finds a path, prints it.
//   rustc navbake_sketch.rs -L LIBDIR -l navbake_runtime -C link-arg=-Wl,-rpath,LIBDIR
use std::ffi::{c_char, c_int, CStr, CString};
use std::os::raw::c_void;

#[repr(C)]
pub struct NavMesh { _private: [u8; 0] }
#[repr(C)]
pub struct NavQuery { _private: [u8; 0] }

#[repr(C)]
#[derive(Default)]
pub struct NavPathOptions {
    pub size: usize,
    pub half_extents: [f32; 3],
    pub funnel: i32,
    pub simplify: i32,
    pub smooth: i32,
    pub optimal: i32,
    pub include_area_mask: u64,
    pub exclude_area_mask: u64,
    pub max_nodes: u32,
}

pub const NAV_OK: c_int = 0;
pub const NAV_BUFFER_TOO_SMALL: c_int = 4;

extern "C" {
    fn nav_abi_version() -> u32;
    fn nav_last_error() -> *const c_char;
    fn nav_status_name(status: c_int) -> *const c_char;
    fn nav_mesh_load(path: *const c_char, out: *mut *mut NavMesh) -> c_int;
    fn nav_mesh_load_memory(bytes: *const c_void, size: usize, out: *mut *mut NavMesh) -> c_int;
    fn nav_mesh_free(mesh: *mut NavMesh);
    fn nav_query_create(mesh: *const NavMesh, out: *mut *mut NavQuery) -> c_int;
    fn nav_query_free(query: *mut NavQuery);
    fn nav_path_options_defaults(options: *mut NavPathOptions) -> c_int;
    fn nav_find_path(query: *mut NavQuery, start: *const f32, end: *const f32,
                     options: *const NavPathOptions, points_xyz: *mut f32, max_points: usize,
                     point_count: *mut usize, length_m: *mut f32) -> c_int;
}

fn text(p: *const c_char) -> String { unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned() }

fn main() {
    let path = std::env::args().nth(1).expect("usage: navbake_sketch LEVEL.nav");
    assert_eq!(unsafe { nav_abi_version() }, 2, "built against ABI 2");
    let c_path = CString::new(path).unwrap();
    let mut mesh: *mut NavMesh = std::ptr::null_mut();
    let status = unsafe { nav_mesh_load(c_path.as_ptr(), &mut mesh) };
    if status != NAV_OK {
        eprintln!("nav_mesh_load: {}", text(unsafe { nav_last_error() }));
        std::process::exit(2);
    }
    let mut query: *mut NavQuery = std::ptr::null_mut();
    assert_eq!(unsafe { nav_query_create(mesh, &mut query) }, NAV_OK);
    let mut options = NavPathOptions::default();
    unsafe { nav_path_options_defaults(&mut options) };
    let (start, end) = ([-40.0f32, 0.0, -40.0], [40.0f32, 0.0, 40.0]);
    let (mut count, mut length) = (0usize, 0f32);
    // Ask for the size, then fetch the points.
    let mut status = unsafe { nav_find_path(query, start.as_ptr(), end.as_ptr(), &options,
                                            std::ptr::null_mut(), 0, &mut count, &mut length) };
    let mut points = vec![0f32; 3 * count];
    if status == NAV_BUFFER_TOO_SMALL {
        status = unsafe { nav_find_path(query, start.as_ptr(), end.as_ptr(), &options,
                                        points.as_mut_ptr(), count, &mut count, &mut length) };
    }
    println!("status {}, {} points, {:.2} m", text(unsafe { nav_status_name(status) }), count, length);
    for p in points.chunks(3) { println!("  {:.3} {:.3} {:.3}", p[0], p[1], p[2]); }
    // Bad bytes: a status and a message, never a crash.
    let mut bad: *mut NavMesh = std::ptr::null_mut();
    let junk = [0u8; 16];
    let rejected = unsafe { nav_mesh_load_memory(junk.as_ptr() as *const c_void, junk.len(), &mut bad) };
    println!("junk: {}: {}", text(unsafe { nav_status_name(rejected) }), text(unsafe { nav_last_error() }));
    unsafe { nav_query_free(query); nav_mesh_free(mesh); }
}
