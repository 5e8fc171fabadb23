using System;
using System.IO;
using System.Text;
using GPUAnimBaker;
using GPUAnimBaker.Samples.Demo;

// gpuanim-demo-frames OUT: writes the demo sample's creature as the offline chain's input, so
// it can be baked by gpuanim-bake, checked by gpuanim-check and played by the shaders on
// llvmpipe: OUT/Creature/Sway/0000.obj ... (the skinned positions at the frame times the bake
// samples, FramePlanner's) and OUT/creature.json (the clip, the triangles, the trail copies and
// the six afterimage recipes of DemoLayout).
static class DemoFrames
{
    static int Main(string[] args)
    {
        if (args.Length != 1 || args[0].StartsWith("-"))
        {
            Console.Error.WriteLine("usage: gpuanim-demo-frames OUT_FOLDER\n" +
                                    "writes the demo sample's creature frames (OBJ) and creature.json into OUT_FOLDER");
            return 2;
        }
        var root = args[0];
        var creature = new DemoCreature();
        var plan = FramePlanner.Plan((float)DemoCreature.ClipLength, DemoCreature.FrameRate, true);
        var frames = Path.Combine("Creature", DemoCreature.ClipName);
        Directory.CreateDirectory(Path.Combine(root, frames));
        for (var f = 0; f < plan.FrameCount; f++)
        {
            var pose = creature.Pose(plan.TimeOf(f));
            var xyz = new float[pose.Length];
            for (var i = 0; i < pose.Length; i++) xyz[i] = (float)pose[i];
            ObjWriter.WritePositions(Path.Combine(root, frames, f.ToString("0000") + ".obj"), xyz);
        }

        var json = new JsonWriter().BeginObject()
            .Value("name", "Creature")
            .Value("vertexCount", DemoCreature.VertexCount)
            .BeginObject("clip")
            .Value("name", DemoCreature.ClipName)
            .Value("length", plan.Length)
            .Value("loop", plan.Loop)
            .Value("frameCount", plan.FrameCount)
            .Value("frames", frames.Replace('\\', '/'))
            .EndObject()
            .Values("triangles", Array.ConvertAll(creature.Triangles, t => (float)t))
            .Value("copies", DemoLayout.TrailCopies)
            .BeginArray("recipes");
        foreach (var r in DemoLayout.Recipes())
            json.BeginObject()
                .Value("name", r.Name)
                .Value("displayMode", r.DisplayMode.ToString())
                .Value("blendMode", r.BlendMode.ToString())
                .Value("fadeStep", r.FadeStep)
                .Value("animStep", r.AnimStep)
                .Values("offsetStep", r.OffsetX, r.OffsetY, r.OffsetZ)
                .EndObject();
        json.EndArray().EndObject();
        File.WriteAllText(Path.Combine(root, "creature.json"), json + "\n", new UTF8Encoding(false));
        Console.WriteLine(Path.Combine(root, "creature.json"));
        return 0;
    }
}
