using System;
using System.IO;
using System.Linq;

namespace GPUAnimBaker.Offline
{
    /// <summary>
    /// gpuanim-bake JOB.json --out DIR: bakes OBJ frame folders into a bundle (maps, manifest.json,
    /// reference frames) exactly as the Unity baker's validation export writes it.
    /// </summary>
    static class Program
    {
        const string Usage =
            "usage: gpuanim-bake JOB.json --out DIR\n\n" +
            "Bakes the clips of a job into a bundle: manifest.json, position maps and reference/<clip>/ frames.\n\n" +
            "JOB.json:\n" +
            "  {\"name\": \"Fox\", \"precision\": \"rgb24\", \"layout\": \"atlas\", \"maxWidth\": 2048,\n" +
            "   \"clips\": [{\"name\": \"Run\", \"length\": 1.158, \"loop\": true, \"frames\": \"frames/Run\"}]}\n" +
            "  precision: rgb24 (default) | rgb24-axis | rgb24x2 | half\n" +
            "  layout:    per-clip (default) | atlas\n" +
            "  frames:    a folder of OBJ files, one per frame in name order, evenly spaced over\n" +
            "             [0, length) when the clip loops and [0, length] when it does not;\n" +
            "             relative paths are relative to the job file's folder.\n\n" +
            "Exit status: 0 baked, 1 bad input (one line says which file and what to do), 2 bad usage.";

        static int Main(string[] args)
        {
            if (args.Contains("--help") || args.Contains("-h"))
            {
                Console.WriteLine(Usage);
                return 0;
            }
            if (args.Contains("--version"))
            {
                Console.WriteLine("gpuanim-bake " + PackageVersion.Value);
                return 0;
            }
            string job = null, outDir = null;
            for (var i = 0; i < args.Length; i++)
            {
                if (args[i] == "--out" && i + 1 < args.Length) outDir = args[++i];
                else if (job == null && !args[i].StartsWith("-")) job = args[i];
                else return UsageError($"unexpected argument '{args[i]}'");
            }
            if (job == null || outDir == null) return UsageError("a job file and --out DIR are required");
            try
            {
                var input = LoadJob(job, out var referenceFiles);
                var result = Baker.Bake(input);
                BundleWriter.Write(outDir, input, result, PngWriter.EncodeRgb24, (c, f, path) => File.Copy(referenceFiles[c][f], path));
                Report(outDir, input, result);
                return 0;
            }
            catch (BakeException e)
            {
                Console.Error.WriteLine("gpuanim-bake: error: " + e.OneLine);
                return 1;
            }
        }

        /// <summary>Reads the job and every OBJ frame it names into a bake input.</summary>
        static BakeInput LoadJob(string jobPath, out string[][] referenceFiles)
        {
            var settings = JobFile.Load(jobPath, out var job);
            var input = new BakeInput { Name = job.Name, Settings = settings };
            input.Source.Input = Path.GetFileName(jobPath);
            var jobDir = Path.GetDirectoryName(Path.GetFullPath(jobPath));
            referenceFiles = new string[job.Clips.Length][];
            for (var c = 0; c < job.Clips.Length; c++)
            {
                var entry = job.Clips[c];
                var folder = Path.Combine(jobDir, entry.Frames);
                if (!Directory.Exists(folder))
                    throw new BakeException(folder, $"frame folder of clip '{entry.Name}' does not exist (named in {jobPath})");
                var files = Directory.GetFiles(folder, "*.obj").OrderBy(f => Path.GetFileName(f), StringComparer.Ordinal).ToArray();
                if (files.Length == 0)
                    throw new BakeException(folder, $"frame folder of clip '{entry.Name}' has no .obj files; export one OBJ per frame");
                var clip = new ClipFrames { Name = entry.Name, Length = (float)entry.Length.Value, Loop = entry.Loop };
                foreach (var file in files)
                {
                    clip.Frames.Add(ObjReader.ReadPositions(file));
                    clip.FrameSources.Add(file);
                }
                input.Clips.Add(clip);
                referenceFiles[c] = files;
            }
            return input;
        }

        static void Report(string outDir, BakeInput input, BakeResult result)
        {
            var plan = result.Plan;
            Console.WriteLine($"baked '{input.Name}': {plan.VertexCount} vertices, {input.Clips.Count} clips, " +
                              $"{plan.Precision.ToName()}, {plan.Layout.ToName()}, {plan.RowsPerFrame} row(s) per frame");
            foreach (var map in plan.Maps)
                Console.WriteLine($"  {string.Join(" + ", map.Files)}  {map.Width} x {map.Height}");
            Console.WriteLine($"  texture memory {plan.TextureBytes / 1024.0:0.0} KiB -> {Path.GetFullPath(outDir)}");
        }

        static int UsageError(string message)
        {
            Console.Error.WriteLine("gpuanim-bake: error: " + message);
            Console.Error.WriteLine("usage: gpuanim-bake JOB.json --out DIR   (--help for the job format)");
            return 2;
        }
    }
}
