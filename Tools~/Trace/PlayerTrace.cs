using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace GPUAnimBaker.Trace
{
    /// <summary>
    /// Prints, as JSON lines, the per-instance shader properties the core's PlayerStateMachine
    /// writes along scripted scenarios, beside what the core says the shader must show at sampled
    /// times (alpha, play time, cross-fade weight). The shader tests replay the properties on
    /// llvmpipe and compare, so the C# state machine and the HLSL decode cannot drift apart.
    /// Usage: gpuanim-player-trace FIRSTROW,FRAMES,ROWS,LOOP,LENGTH FIRSTROW,FRAMES,ROWS,LOOP,LENGTH
    /// </summary>
    static class PlayerTrace
    {
        static int Main(string[] args)
        {
            if (args.Length != 2)
            {
                Console.Error.WriteLine("usage: gpuanim-player-trace CLIP_A CLIP_B   (each FIRSTROW,FRAMES,ROWS,LOOP,LENGTH)");
                return 2;
            }
            var a = Parse(args[0]);
            var b = Parse(args[1]);
            var scenarios = new List<KeyValuePair<string, Action<PlayerStateMachine, Action<string, double>>>>
            {
                Scenario("fade-in", (m, sample) => { m.Play(1.0, a); sample("fade-in", 1.1); sample("fade-in", 1.3); }),
                Scenario("end-during-fade-in", (m, sample) => { m.Play(1.0, a); m.End(1.1); sample("ending", 1.15); sample("ending", 1.3); }),
                Scenario("restart-during-fade-out", (m, sample) => { m.Play(1.0, a); m.End(3.0); m.Play(3.2, b, 0.1f); sample("restarted", 3.3); }),
                Scenario("pause", (m, sample) => { m.Play(1.0, a); m.Pause(2.0); sample("paused", 2.7); m.Resume(3.0); sample("resumed", 3.4); }),
                Scenario("speed", (m, sample) => { m.Play(1.0, a); m.SetSpeed(2.0, -0.5f); sample("backwards", 2.6); }),
                Scenario("cross-fade", (m, sample) => { m.Play(1.0, a); m.CrossFade(2.0, b, 0.4f); sample("blending", 2.1); sample("blending", 2.5); }),
                Scenario("cross-fade-twice", (m, sample) => { m.Play(1.0, a); m.CrossFade(2.0, b, 0.4f); m.CrossFade(2.3, a, 0.4f); sample("again", 2.45); }),
            };
            foreach (var scenario in scenarios)
            {
                var machine = new PlayerStateMachine(new PlayerOptions { FadeIn = 0.5f, FadeOut = 0.4f });
                scenario.Value(machine, (label, now) => Console.WriteLine(Line(scenario.Key + "/" + label, machine, now)));
            }
            return 0;
        }

        static KeyValuePair<string, Action<PlayerStateMachine, Action<string, double>>> Scenario(
            string name, Action<PlayerStateMachine, Action<string, double>> run) =>
            new KeyValuePair<string, Action<PlayerStateMachine, Action<string, double>>>(name, run);

        static PlayerClip Parse(string text)
        {
            var p = text.Split(',');
            return new PlayerClip(int.Parse(p[0], CultureInfo.InvariantCulture), int.Parse(p[1], CultureInfo.InvariantCulture),
                int.Parse(p[2], CultureInfo.InvariantCulture), p[3] == "1", float.Parse(p[4], CultureInfo.InvariantCulture));
        }

        static string Line(string name, PlayerStateMachine m, double now)
        {
            var p = m.Properties;
            var json = new StringBuilder();
            json.Append("{\"name\": \"").Append(name).Append("\", \"now\": ").Append(Number(now));
            json.Append(", \"clip\": ").Append(Vector(p.Clip)).Append(", \"length\": ").Append(Number(p.Length));
            json.Append(", \"time\": ").Append(Vector(p.Time)).Append(", \"fade\": ").Append(Vector(p.Fade));
            json.Append(", \"clipFrom\": ").Append(Vector(p.ClipFrom)).Append(", \"timeFrom\": ").Append(Vector(p.TimeFrom));
            json.Append(", \"alpha\": ").Append(Number(m.AlphaAt(now))).Append(", \"playTime\": ").Append(Number(m.PlayTimeAt(now)));
            json.Append(", \"weight\": ").Append(Number(m.CrossFadeWeightAt(now)));
            var fromTime = (now - p.TimeFrom.X) * p.TimeFrom.Z + p.TimeFrom.Y;
            json.Append(", \"fromPlayTime\": ").Append(Number(fromTime)).Append('}');
            return json.ToString();
        }

        static string Vector(Float4 v) => "[" + Number(v.X) + ", " + Number(v.Y) + ", " + Number(v.Z) + ", " + Number(v.W) + "]";

        static string Number(double value) => value.ToString("R", CultureInfo.InvariantCulture);
    }
}
