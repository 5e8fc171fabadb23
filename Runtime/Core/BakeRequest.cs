using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>A model and the options it is baked with.</summary>
    internal sealed class BakeRequest
    {
        public ModelFacts Model = new ModelFacts();
        public BakeSettings Settings = new BakeSettings();
        public MeshBuildSettings Mesh = new MeshBuildSettings();

        /// <summary>
        /// Checks the request and plans the bake before anything is sampled or written: frames per clip,
        /// map layout, index format and every output path. Throws <see cref="BakeException"/> naming the
        /// asset and the fix.
        /// </summary>
        public BakePlan Plan()
        {
            var asset = Model.AssetPath;
            if (Model.SkinnedRenderers == 0)
                throw new BakeException(asset, "has no SkinnedMeshRenderer with a mesh; GPU baking samples skinned meshes. " +
                                               "Pick the model (or a prefab of it) that has the skinned mesh");
            if (Model.VertexCount < 1) throw new BakeException(asset, "the skinned meshes have no vertices; re-import the model");
            var legacy = Model.Clips.FindAll(c => c.Legacy);
            if (!Model.HasAnimation || legacy.Count == 0)
                throw new BakeException(asset, "has no Legacy animation clip, and the bake samples clips with the Legacy Animation " +
                                               "component. Click 'Normalize import settings' in the bake window (Animation Type: Legacy, " +
                                               "Anim. Compression: Off) and bake again");

            var plan = new BakePlan { ModelName = OutputNames.ModelName(asset) };
            foreach (var clip in legacy)
            {
                if (!clip.Include) continue;
                var subject = $"clip '{clip.Name}' of {asset}";
                try
                {
                    plan.FramePlans.Add(FramePlanner.Plan(clip.Length, clip.FrameRate, clip.Loop, clip.SampleRate));
                }
                catch (BakeException e)
                {
                    throw new BakeException(subject, e.Message + "; untick the clip, or fix its range in the model's Animation import tab");
                }
                plan.Clips.Add(clip);
            }
            if (plan.Clips.Count == 0) throw new BakeException(asset, "no clip is included; tick at least one clip to bake");

            plan.Uses32BitIndices = IndexFormatRule.Needs32Bit(asset, Model.VertexCount, Mesh.Copies, Mesh.Allow32BitIndices);
            var names = new List<string>();
            var frames = new List<int>();
            for (var i = 0; i < plan.Clips.Count; i++)
            {
                names.Add(plan.Clips[i].Name);
                frames.Add(plan.FramePlans[i].FrameCount);
            }
            try
            {
                plan.Layout = LayoutPlan.Create(plan.ModelName, Settings.Precision, Settings.Layout, Model.VertexCount, Settings.MaxWidth, Settings.MaxHeight, names, frames,
                    Settings.NormalEncoding);
            }
            catch (BakeException e)
            {
                throw new BakeException(asset, (e.Subject != null && e.Subject != plan.ModelName ? e.Subject + ": " : "") + e.Message);
            }
            plan.Outputs = OutputNames.All(asset, plan.Layout, Mesh.Copies, Model.Materials);
            plan.SampleRate = CommonSampleRate(plan.Clips);
            return plan;
        }

        /// <summary>The override every included clip shares, or 0 when they differ or use their own rates.</summary>
        static float CommonSampleRate(List<ClipChoice> clips)
        {
            var rate = clips[0].SampleRate;
            foreach (var clip in clips)
                if (clip.SampleRate != rate) return 0f;
            return rate > 0f ? rate : 0f;
        }
    }
}
