using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// Wakes players only when they have something to do (fade-in or fade-out done), so thousands
    /// of looping players cost nothing per frame: one heap peek. Engine-free; a single runner
    /// component ticks it.
    /// </summary>
    internal sealed class PlayerScheduler<T> where T : class
    {
        struct Entry
        {
            public double Time;
            public T Player;
            public long Stamp;
        }

        readonly List<Entry> heap = new List<Entry>();
        // The stamp of each player's live request; stamps only grow, so a superseded entry
        // left in the heap never matches again.
        readonly Dictionary<T, long> stamps = new Dictionary<T, long>();
        long nextStamp;

        /// <summary>Entries in the heap, stale ones included.</summary>
        public int Count => heap.Count;

        /// <summary>Wakes <paramref name="player"/> at <paramref name="time"/>, replacing an earlier request; infinity cancels.</summary>
        public void Schedule(T player, double time)
        {
            if (double.IsInfinity(time) || double.IsNaN(time))
            {
                stamps.Remove(player);
                return;
            }
            var stamp = ++nextStamp;
            stamps[player] = stamp;
            heap.Add(new Entry { Time = time, Player = player, Stamp = stamp });
            SiftUp(heap.Count - 1);
        }

        /// <summary>Forgets every request.</summary>
        public void Clear()
        {
            heap.Clear();
            stamps.Clear();
        }

        /// <summary>Forgets a player (destroyed or disabled).</summary>
        public void Cancel(T player)
        {
            stamps.Remove(player);
        }

        /// <summary>Adds every player due at <paramref name="now"/> to <paramref name="due"/>, earliest first.</summary>
        public void TakeDue(double now, List<T> due)
        {
            while (heap.Count > 0 && heap[0].Time <= now)
            {
                var entry = heap[0];
                RemoveTop();
                if (stamps.TryGetValue(entry.Player, out var stamp) && stamp == entry.Stamp)
                {
                    stamps.Remove(entry.Player);
                    due.Add(entry.Player);
                }
            }
        }

        void RemoveTop()
        {
            var last = heap.Count - 1;
            heap[0] = heap[last];
            heap.RemoveAt(last);
            if (heap.Count > 0) SiftDown(0);
        }

        void SiftUp(int i)
        {
            while (i > 0)
            {
                var parent = (i - 1) / 2;
                if (heap[parent].Time <= heap[i].Time) break;
                Swap(i, parent);
                i = parent;
            }
        }

        void SiftDown(int i)
        {
            while (true)
            {
                var left = 2 * i + 1;
                if (left >= heap.Count) break;
                var child = left + 1 < heap.Count && heap[left + 1].Time < heap[left].Time ? left + 1 : left;
                if (heap[i].Time <= heap[child].Time) break;
                Swap(i, child);
                i = child;
            }
        }

        void Swap(int a, int b)
        {
            var t = heap[a];
            heap[a] = heap[b];
            heap[b] = t;
        }
    }
}
