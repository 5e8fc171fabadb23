using System;
using System.IO;
using System.Runtime.Serialization;
using System.Runtime.Serialization.Json;

namespace GPUAnimBaker.Offline
{
    /// <summary>A bake job: the JSON file `gpuanim-bake JOB.json` reads.</summary>
    [DataContract]
    sealed class JobFile
    {
        [DataMember(Name = "name")] public string Name;
        [DataMember(Name = "precision")] public string Precision;
        [DataMember(Name = "layout")] public string Layout;
        [DataMember(Name = "maxWidth")] public int? MaxWidth;
        [DataMember(Name = "clips")] public JobClip[] Clips;

        /// <summary>Reads and checks a job file; every problem becomes a <see cref="BakeException"/> naming it.</summary>
        public static BakeSettings Load(string path, out JobFile job)
        {
            if (!File.Exists(path)) throw new BakeException(path, "no such job file");
            try
            {
                using (var stream = File.OpenRead(path))
                    job = (JobFile)new DataContractJsonSerializer(typeof(JobFile)).ReadObject(stream);
            }
            catch (SerializationException e)
            {
                throw new BakeException(path, "not a valid job file: " + FirstLine(e.Message) +
                                              "; see `gpuanim-bake --help` for the format");
            }
            if (job == null) throw new BakeException(path, "the job file is empty; it needs an object with 'name' and 'clips'");
            if (string.IsNullOrWhiteSpace(job.Name)) throw new BakeException(path, "'name' is missing; name the model");
            if (job.Clips == null || job.Clips.Length == 0) throw new BakeException(path, "'clips' is missing or empty; list at least one clip");

            var settings = new BakeSettings();
            if (job.Precision != null && !PrecisionNames.TryParse(job.Precision, out settings.Precision))
                throw new BakeException(path, $"unknown precision '{job.Precision}'; use one of {PrecisionNames.AllNames}");
            if (job.Layout != null && !LayoutNames.TryParse(job.Layout, out settings.Layout))
                throw new BakeException(path, $"unknown layout '{job.Layout}'; use one of {LayoutNames.AllNames}");
            if (job.MaxWidth.HasValue) settings.MaxWidth = job.MaxWidth.Value;
            for (var i = 0; i < job.Clips.Length; i++)
            {
                var clip = job.Clips[i];
                if (clip == null || string.IsNullOrWhiteSpace(clip.Name))
                    throw new BakeException(path, $"clip {i + 1} has no 'name'");
                if (!clip.Length.HasValue)
                    throw new BakeException(path, $"clip '{clip.Name}' has no 'length' (seconds)");
                if (string.IsNullOrWhiteSpace(clip.Frames))
                    throw new BakeException(path, $"clip '{clip.Name}' has no 'frames' folder");
            }
            return settings;
        }

        static string FirstLine(string message)
        {
            var end = message.IndexOfAny(new[] { '\r', '\n' });
            return end < 0 ? message : message.Substring(0, end);
        }
    }

    [DataContract]
    sealed class JobClip
    {
        [DataMember(Name = "name")] public string Name;
        [DataMember(Name = "length")] public double? Length;
        [DataMember(Name = "loop")] public bool Loop;

        /// <summary>Folder of OBJ files, one per frame in name order; relative to the job file's folder.</summary>
        [DataMember(Name = "frames")] public string Frames;
    }
}
