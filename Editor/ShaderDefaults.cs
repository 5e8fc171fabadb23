using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// The shader baked materials get unless the artist picks another. The bake window also holds it
    /// as a default reference in BakeWindow.cs.meta; batch mode looks it up by name.
    /// </summary>
    static class ShaderDefaults
    {
        public const string UnlitName = ShaderNames.Unlit;

        /// <summary>The default shader, looked up by name (null when it is missing).</summary>
        public static Shader Unlit => Shader.Find(UnlitName);
    }
}
