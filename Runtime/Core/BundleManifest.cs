namespace GPUAnimBaker
{
    /// <summary>Writes manifest.json, the bundle contract of Documentation~/bundle-format.md.</summary>
    public static class BundleManifest
    {
        public const string Format = "gpuanim-bundle";
        public const int FormatVersion = 1;
        public const string FileName = "manifest.json";

        public static string ToJson(BakeInput input, BakeResult result)
        {
            var plan = result.Plan;
            var p = result.SamplerParams;
            var b = result.Bounds;
            var json = new JsonWriter().BeginObject()
                .Value("format", Format)
                .Value("formatVersion", FormatVersion)
                .Value("name", input.Name)
                .Value("vertexCount", plan.VertexCount)
                .Value("precision", plan.Precision.ToName())
                .Value("layout", plan.Layout.ToName())
                .BeginObject("samplerParams")
                .Values("offset", p.OffsetX, p.OffsetY, p.OffsetZ)
                .Values("scale", p.ScaleX, p.ScaleY, p.ScaleZ)
                .EndObject()
                .BeginObject("bounds")
                .Values("min", (float)b.MinX, (float)b.MinY, (float)b.MinZ)
                .Values("max", (float)b.MaxX, (float)b.MaxY, (float)b.MaxZ)
                .EndObject();

            json.BeginArray("maps");
            foreach (var map in plan.Maps)
            {
                json.BeginObject()
                    .Value("name", map.Name)
                    .Value("width", map.Width)
                    .Value("height", map.Height)
                    .Value("textureFormat", plan.Precision.TextureFormat().ToString())
                    .Values("files", map.Files)
                    .EndObject();
            }
            json.EndArray();

            json.BeginArray("clips");
            for (var i = 0; i < input.Clips.Count; i++)
            {
                var clip = input.Clips[i];
                var placement = plan.Clips[i];
                json.BeginObject()
                    .Value("name", clip.Name)
                    .Value("map", placement.Map)
                    .Value("firstRow", placement.FirstRow)
                    .Value("frames", placement.Frames)
                    .Value("rowsPerFrame", placement.RowsPerFrame)
                    .Value("length", clip.Length)
                    .Value("loop", clip.Loop)
                    .Value("reference", FileNames.ReferenceFolder(clip.Name))
                    .EndObject();
            }
            json.EndArray();

            json.BeginObject("source")
                .Value("tool", input.Source.Tool)
                .Value("toolVersion", input.Source.ToolVersion)
                .Value("input", input.Source.Input)
                .EndObject();
            json.BeginObject("settings").Value("maxWidth", plan.MaxWidth).Value("maxHeight", plan.MaxHeight);
            if (input.Settings.SampleRate > 0f) json.Value("sampleRate", input.Settings.SampleRate);
            if (input.Settings.AllowFarVertices) json.Value("allowFarVertices", true);
            json.EndObject();
            return json.EndObject() + "\n";
        }
    }
}
