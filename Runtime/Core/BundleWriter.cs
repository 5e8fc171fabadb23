using System;
using System.IO;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>
    /// Writes a bundle folder (Documentation~/bundle-format.md) all at once: everything goes into a
    /// hidden sibling folder first and is moved into place at the end, so a failed bake leaves no
    /// partial bundle. An existing folder is replaced only when it is empty or an earlier bundle.
    /// The offline command and the Unity validation export both write bundles with it.
    /// </summary>
    public static class BundleWriter
    {
        /// <summary>
        /// Writes <paramref name="outDir"/>. <paramref name="encodePng"/>(width, height, texels) encodes an RGB24
        /// map (texel order, row 0 at the bottom) as PNG with a library of the host: Unity's EncodeToPNG,
        /// or System.Drawing offline. <paramref name="writeReference"/>(clip, frame, path) writes one
        /// reference frame; when null, each frame is written as OBJ from the positions that were baked.
        /// </summary>
        public static void Write(string outDir, BakeInput input, BakeResult result, Func<int, int, byte[], byte[]> encodePng,
            Action<int, int, string> writeReference = null)
        {
            outDir = Path.GetFullPath(outDir.TrimEnd(Path.DirectorySeparatorChar, '/'));
            RequireReplaceable(outDir);
            var parent = Path.GetDirectoryName(outDir);
            if (!Directory.Exists(parent))
                throw new BakeException(parent, "the output folder's parent does not exist; create it or choose another output folder");
            var staging = Path.Combine(parent, "." + Path.GetFileName(outDir) + ".partial-" + Guid.NewGuid().ToString("N"));
            try
            {
                Directory.CreateDirectory(staging);
                WriteContents(staging, input, result, encodePng, writeReference);
                Replace(staging, outDir);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                TryDelete(staging);
                throw new BakeException(outDir, $"cannot write the bundle ({e.Message}); choose a writable output folder");
            }
            catch
            {
                TryDelete(staging);
                throw;
            }
        }

        static void WriteContents(string dir, BakeInput input, BakeResult result, Func<int, int, byte[], byte[]> encodePng,
            Action<int, int, string> writeReference)
        {
            var plan = result.Plan;
            for (var m = 0; m < plan.Maps.Length; m++)
            {
                var map = plan.Maps[m];
                for (var f = 0; f < map.Files.Length; f++)
                {
                    var path = Path.Combine(dir, map.Files[f]);
                    if (plan.Precision == Precision.Half)
                        using (var stream = File.Create(path))
                            NpyWriter.WriteHalfMap(stream, map.Width, map.Height, result.Maps[m][f]);
                    else
                        File.WriteAllBytes(path, encodePng(map.Width, map.Height, result.Maps[m][f]));
                }
            }
            for (var c = 0; c < input.Clips.Count; c++)
            {
                var clip = input.Clips[c];
                var folder = Path.Combine(dir, FileNames.ReferenceFolder(clip.Name));
                Directory.CreateDirectory(folder);
                for (var f = 0; f < clip.Frames.Count; f++)
                {
                    var path = Path.Combine(folder, FileNames.ReferenceFrame(f));
                    if (writeReference != null) writeReference(c, f, path);
                    else ObjWriter.WritePositions(path, clip.Frames[f]);
                }
            }
            File.WriteAllText(Path.Combine(dir, BundleManifest.FileName), BundleManifest.ToJson(input, result), new UTF8Encoding(false));
        }

        /// <summary>Refuses to replace a folder that holds anything but an earlier bundle.</summary>
        static void RequireReplaceable(string outDir)
        {
            if (File.Exists(outDir)) throw new BakeException(outDir, "is a file, not a folder; choose another output folder");
            if (!Directory.Exists(outDir) || Directory.GetFileSystemEntries(outDir).Length == 0) return;
            var manifest = Path.Combine(outDir, BundleManifest.FileName);
            if (!File.Exists(manifest) || !File.ReadAllText(manifest).Contains("\"" + BundleManifest.Format + "\""))
                throw new BakeException(outDir, "the folder exists and is not a bundle; it was left untouched. Choose an empty or new output folder");
        }

        static void Replace(string staging, string outDir)
        {
            if (!Directory.Exists(outDir))
            {
                Directory.Move(staging, outDir);
                return;
            }
            var old = staging + ".old";
            Directory.Move(outDir, old);
            Directory.Move(staging, outDir);
            TryDelete(old);
        }

        static void TryDelete(string dir)
        {
            try
            {
                if (Directory.Exists(dir)) Directory.Delete(dir, true);
            }
            catch (Exception)
            {
                // Best effort: a leftover hidden folder is harmless, the real error matters more.
            }
        }
    }
}
