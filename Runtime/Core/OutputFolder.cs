using System;
using System.Collections.Generic;
using System.IO;

namespace GPUAnimBaker
{
    /// <summary>Checks, before anything is written, that a bake can write its folder and update its files.</summary>
    internal static class OutputFolder
    {
        /// <summary>
        /// Throws, naming <paramref name="subject"/>, when <paramref name="folder"/> (or the nearest
        /// existing folder above it, where it will be created) is not writable, or one of
        /// <paramref name="filesToUpdate"/> is read-only. The probe file it writes is deleted at once.
        /// </summary>
        public static void RequireWritable(string folder, string subject, IEnumerable<string> filesToUpdate = null)
        {
            var existing = Path.GetFullPath(folder);
            while (!Directory.Exists(existing))
            {
                if (File.Exists(existing))
                    throw new BakeException(subject, $"'{existing}' is a file where the output folder should be; move or rename it");
                var parent = Path.GetDirectoryName(existing);
                if (string.IsNullOrEmpty(parent) || parent == existing)
                    throw new BakeException(subject, $"no folder of '{folder}' exists; choose another output folder");
                existing = parent;
            }
            var probe = Path.Combine(existing, ".gpuanim-write-test-" + Guid.NewGuid().ToString("N"));
            try
            {
                using (File.Create(probe, 1, FileOptions.DeleteOnClose)) { }
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new BakeException(subject,
                    $"the output folder '{existing}' is read-only ({e.Message}); make it writable (check it out in version control " +
                    "or clear its read-only flag) and bake again");
            }
            finally
            {
                if (File.Exists(probe)) File.Delete(probe);
            }
            if (filesToUpdate == null) return;
            foreach (var file in filesToUpdate)
                if (File.Exists(file) && (File.GetAttributes(file) & FileAttributes.ReadOnly) != 0)
                    throw new BakeException(file,
                        "is read-only, and the bake updates it in place; make it writable (check it out in version control " +
                        "or clear its read-only flag) and bake again");
        }
    }
}
