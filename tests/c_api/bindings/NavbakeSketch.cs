// NavbakeSketch.cs: the C# P/Invoke sketch of docs/c-api.md. The ctest c_api.bindings.csharp
// compiles it with mcs and runs it with mono when both are found (mono-mcs is a Debian 12
// package; it is not installed on the project's machines, so the test is not registered there).
//   mcs -out:sketch.exe NavbakeSketch.cs && LD_LIBRARY_PATH=LIBDIR mono sketch.exe LEVEL.nav
using System;
using System.Runtime.InteropServices;

static class Nav {
  const string Lib = "navbake_runtime";  // libnavbake_runtime.so (navbake_runtime.dll elsewhere)

  [StructLayout(LayoutKind.Sequential)]
  public struct PathOptions {
    public UIntPtr size;
    [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public float[] halfExtents;
    public int funnel, simplify, smooth, optimal;
    public ulong includeAreaMask, excludeAreaMask;
    public uint maxNodes;
  }

  public const int Ok = 0, BufferTooSmall = 4;

  [DllImport(Lib)] public static extern uint nav_abi_version();
  [DllImport(Lib)] public static extern IntPtr nav_last_error();
  [DllImport(Lib)] public static extern IntPtr nav_status_name(int status);
  [DllImport(Lib)] public static extern int nav_mesh_load([MarshalAs(UnmanagedType.LPUTF8Str)] string path, out IntPtr mesh);
  [DllImport(Lib)] public static extern void nav_mesh_free(IntPtr mesh);
  [DllImport(Lib)] public static extern int nav_query_create(IntPtr mesh, out IntPtr query);
  [DllImport(Lib)] public static extern void nav_query_free(IntPtr query);
  [DllImport(Lib)] public static extern int nav_path_options_defaults(ref PathOptions options);
  [DllImport(Lib)] public static extern int nav_find_path(IntPtr query, float[] start, float[] end, ref PathOptions options,
                                                          float[] pointsXyz, UIntPtr maxPoints, out UIntPtr pointCount, out float lengthM);

  public static string Text(IntPtr p) { return Marshal.PtrToStringAnsi(p); }
}

static class Sketch {
  static int Main(string[] args) {
    if (Nav.nav_abi_version() != 2) return 3;
    IntPtr mesh, query;
    int status = Nav.nav_mesh_load(args[0], out mesh);
    if (status != Nav.Ok) { Console.Error.WriteLine("nav_mesh_load: " + Nav.Text(Nav.nav_last_error())); return 2; }
    Nav.nav_query_create(mesh, out query);
    var options = new Nav.PathOptions { halfExtents = new float[3] };
    Nav.nav_path_options_defaults(ref options);
    float[] start = { -40f, 0f, -40f }, end = { 40f, 0f, 40f };
    UIntPtr count;
    float length;
    // Ask for the size with an empty array, then fetch the points.
    status = Nav.nav_find_path(query, start, end, ref options, new float[0], UIntPtr.Zero, out count, out length);
    var points = new float[3 * (int)count];
    if (status == Nav.BufferTooSmall) {
      status = Nav.nav_find_path(query, start, end, ref options, points, count, out count, out length);
    }
    Console.WriteLine("status {0}, {1} points, {2:F2} m", Nav.Text(Nav.nav_status_name(status)), count, length);
    for (int i = 0; i < (int)count; ++i) Console.WriteLine("  {0:F3} {1:F3} {2:F3}", points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    Nav.nav_query_free(query);
    Nav.nav_mesh_free(mesh);
    return 0;
  }
}
