using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>What a bake will do, decided before sampling: the plan the window shows.</summary>
    internal sealed class BakePlan
    {
        public string ModelName;

        /// <summary>The included clips, in bake order.</summary>
        public readonly List<ClipChoice> Clips = new List<ClipChoice>();

        /// <summary>Frames and timing of each included clip.</summary>
        public readonly List<FramePlan> FramePlans = new List<FramePlan>();

        public LayoutPlan Layout;
        public bool Uses32BitIndices;
        public List<OutputAsset> Outputs;

        /// <summary>The sample-rate override all clips share (for the manifest), or 0.</summary>
        public float SampleRate;
    }
}
