using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;

namespace GPUAnimBaker.Bench
{
    /// <summary>
    /// Property writes of GPUAnimPlayers: PLAYERS (default 10000) state machines and one scheduler
    /// over a simulated minute at 60 frames per second, driven the way GPUAnimPlayer drives them
    /// (a command, then a MaterialPropertyBlock write only if the version changed). Some players
    /// end and restart, some cross-fade, at random times. Prints writes per frame (all frames, and
    /// frames without commands), the scheduler's cost per frame, and the cost of one transition.
    /// </summary>
    static class PlayerBench
    {
        sealed class Player
        {
            public PlayerStateMachine Machine;
            public int Written = -1;
            public double NextCommand;
        }

        static int Main(string[] args)
        {
            var count = 10000;
            if (args.Length > 1 || (args.Length == 1 && (!int.TryParse(args[0], NumberStyles.None, CultureInfo.InvariantCulture, out count) || count < 1)))
            {
                Console.Error.WriteLine("usage: gpuanim-bench-player [PLAYERS]   (a positive whole number; default 10000)");
                return 2;
            }
            const double frame = 1.0 / 60;
            const int frames = 60 * 60;
            var clips = new[] { new PlayerClip(0, 64, 1, true, 2f), new PlayerClip(64, 32, 1, true, 1f) };
            var random = new Random(1);
            var scheduler = new PlayerScheduler<Player>();
            var players = new List<Player>();
            var writes = 0;
            for (var i = 0; i < count; i++)
            {
                var player = new Player { Machine = new PlayerStateMachine(new PlayerOptions { FadeIn = 0.3f, FadeOut = 0.5f }) };
                player.Machine.Play(0.0, clips[0], (float)random.NextDouble());
                // One player in ten gets a command (end, restart or cross-fade) every 5 to 15 seconds.
                player.NextCommand = i % 10 == 0 ? 5 + random.NextDouble() * 10 : double.PositiveInfinity;
                writes += Flush(player, scheduler);
                players.Add(player);
            }
            Console.WriteLine($"{count} players, {frames} frames of {frame * 1000:0.00} ms; start: {writes} writes (one per player)");

            var due = new List<Player>();
            long steadyFrames = 0, steadyWrites = 0, totalWrites = 0, maxWrites = 0, commands = 0;
            var tick = new Stopwatch();
            for (var f = 1; f <= frames; f++)
            {
                var now = f * frame;
                var frameWrites = 0;
                var frameCommands = 0;
                tick.Start();
                due.Clear();
                scheduler.TakeDue(now, due);
                foreach (var player in due)
                {
                    player.Machine.Update(now);
                    frameWrites += Flush(player, scheduler);
                }
                tick.Stop();
                // Commands a game would issue (they are the state changes).
                for (var i = 0; i < count; i += 10)
                {
                    var player = players[i];
                    if (now < player.NextCommand) continue;
                    frameCommands++;
                    var m = player.Machine;
                    if (m.State == PlayerState.Stopped || m.State == PlayerState.FadeOut) m.Play(now, clips[0]);
                    else if (random.Next(2) == 0) m.End(now);
                    else m.CrossFade(now, clips[m.Clip.FirstRow == 0 ? 1 : 0], 0.25f);
                    player.NextCommand = now + 5 + random.NextDouble() * 10;
                    frameWrites += Flush(player, scheduler);
                }
                commands += frameCommands;
                totalWrites += frameWrites;
                maxWrites = Math.Max(maxWrites, frameWrites);
                if (frameCommands == 0)
                {
                    steadyFrames++;
                    steadyWrites += frameWrites;
                }
            }
            Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "writes per frame: mean {0:0.000}, max {1}; {2} commands issued, {3} writes in all",
                (double)totalWrites / frames, maxWrites, commands, totalWrites));
            Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "steady state: {0} frames without a command, {1} writes in them ({2:0.000} per frame)",
                steadyFrames, steadyWrites, steadyFrames == 0 ? 0.0 : (double)steadyWrites / steadyFrames));
            Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "scheduler tick: {0:0.000} us per frame for {1} players", tick.Elapsed.TotalMilliseconds * 1000 / frames, count));

            // Cost of one transition: the state machine's work, without Unity's property write.
            var machine = new PlayerStateMachine(new PlayerOptions());
            const int repeats = 1000000;
            var watch = Stopwatch.StartNew();
            for (var i = 0; i < repeats; i++)
            {
                var now = i * 0.01;
                machine.Play(now, clips[i & 1]);
                machine.End(now + 0.005);
            }
            watch.Stop();
            Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "one transition (Play or End): {0:0.0} ns", watch.Elapsed.TotalMilliseconds * 1e6 / (2.0 * repeats)));
            watch.Restart();
            for (var i = 0; i < repeats; i++) machine.CrossFade(i * 0.01, clips[i & 1], 0.25f);
            watch.Stop();
            Console.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "one cross-fade: {0:0.0} ns", watch.Elapsed.TotalMilliseconds * 1e6 / repeats));
            return 0;
        }

        /// <summary>What GPUAnimPlayer does after a command or an event: write if changed, reschedule.</summary>
        static int Flush(Player player, PlayerScheduler<Player> scheduler)
        {
            scheduler.Schedule(player, player.Machine.NextEventTime);
            if (player.Written == player.Machine.Version) return 0;
            player.Written = player.Machine.Version;
            return 1;
        }
    }
}
