using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>One model to bake, with its options, shader and optional validation export.</summary>
    sealed class BakeJob
    {
        public ModelSource Source;
        public BakeRequest Request;
        public Shader Shader;

        /// <summary>Folder (outside Assets) to write the validation bundle to, or null for none.</summary>
        public string ExportFolder;
    }
}
