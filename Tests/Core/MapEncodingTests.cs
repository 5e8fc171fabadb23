using System;
using System.Linq;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class MapEncodingTests
    {
        [Test]
        public void EveryPrecisionHasItsPositionEncodingInOrder()
        {
            var positions = MapEncoding.For(StreamKind.Position);
            var precisions = (Precision[])Enum.GetValues(typeof(Precision));
            Assert.AreEqual(precisions.Length, positions.Length);
            foreach (var precision in precisions)
            {
                Assert.AreSame(positions[(int)precision], MapEncoding.Of(precision));
                Assert.AreEqual(StreamKind.Position, MapEncoding.Of(precision).Stream);
            }
        }

        [Test]
        public void EveryStreamHasItsDescriptionInOrder()
        {
            var kinds = (StreamKind[])Enum.GetValues(typeof(StreamKind));
            Assert.AreEqual(kinds.Length, MapStream.All.Length);
            foreach (var kind in kinds)
            {
                Assert.AreEqual(kind, MapStream.Of(kind).Kind);
                Assert.AreEqual(MapStream.Of(kind).Semantic, BundleManifest.StreamName(kind));
                Assert.IsNotEmpty(MapEncoding.For(kind), kind.ToString());
                // Positions encode through PositionEncoder (bounds, precision); every other stream through its entry.
                Assert.AreEqual(kind != StreamKind.Position, MapStream.Of(kind).EncodeFrame != null, kind.ToString());
            }
            CollectionAssert.AllItemsAreUnique(MapStream.All.Select(s => s.Semantic).ToArray());
            CollectionAssert.AllItemsAreUnique(MapStream.All.Select(s => s.ShaderProperty).ToArray());
            Assert.AreEqual("position", MapStream.Of(StreamKind.Position).Semantic);
            Assert.AreEqual("normal", MapStream.Of(StreamKind.Normal).Semantic);
            Assert.AreEqual(ShaderPropertyNames.AnimMap, MapStream.Of(StreamKind.Position).ShaderProperty);
            Assert.AreEqual(ShaderPropertyNames.AnimNormalMap, MapStream.Of(StreamKind.Normal).ShaderProperty);

            var clip = new ClipFrames();
            Assert.AreSame(clip.Positions, clip.Frames(StreamKind.Position));
            Assert.AreSame(clip.Normals, clip.Frames(StreamKind.Normal));
        }

        [Test]
        public void NamesTokensAndKeywordsAreUnique()
        {
            foreach (var field in new Func<MapEncoding, string>[] { e => e.Name, e => e.FileToken, e => e.Keyword })
                CollectionAssert.AllItemsAreUnique(MapEncoding.All.Select(field).Where(v => v != null).ToArray());
            // Every position precision has its keyword; a stream's only encoding needs none.
            foreach (var e in MapEncoding.All)
                Assert.AreEqual(MapEncoding.For(e.Stream).Length > 1, e.Keyword != null, e.Name);
            foreach (var e in MapEncoding.All) Assert.AreSame(e, MapEncoding.Named(e.Name));
            Assert.IsNull(MapEncoding.Named("rgb48"));
        }

        [Test]
        public void TheFactsOfEachEncoding()
        {
            Assert.AreEqual(new[] { "Fox_Run_AnimMap_RGB24x2_Hi.png", "Fox_Run_AnimMap_RGB24x2_Lo.png" },
                OutputNames.MapFiles("Fox_Run_AnimMap_RGB24x2", Precision.Rgb24x2));
            Assert.AreEqual(new[] { "Fox_Run_AnimMap_RGBAHalf.npy" }, OutputNames.MapFiles("Fox_Run_AnimMap_RGBAHalf", Precision.Half));
            Assert.AreEqual(4, MapEncoding.Of(Precision.Rgb24).GpuBytesPerTexel, "RGB24 loads as RGBA32 on most GPUs");
            Assert.AreEqual(3, MapEncoding.Of(Precision.Rgb24).StoredBytesPerTexel);
            Assert.AreEqual(8, MapEncoding.Of(Precision.Half).GpuBytesPerTexel);
            Assert.AreEqual(MapFilter.Bilinear, MapSampling.Filter(Precision.Rgb24Axis, 1));
            Assert.AreEqual(MapFilter.Point, MapSampling.Filter(Precision.Rgb24Axis, 2));
            Assert.AreEqual(MapFilter.Point, MapSampling.Filter(Precision.Rgb24x2, 1));
            var normals = MapEncoding.For(StreamKind.Normal);
            Assert.AreEqual(new[] { "oct24" }, normals.Select(e => e.Name).ToArray());
            Assert.AreEqual(NormalOct24.MaxCode, normals[0].Levels);
            Assert.IsFalse(normals[0].Filterable, "packed 12-bit codes do not interpolate");
            Assert.AreEqual("rgb24 | rgb24-axis | rgb24x2 | half", PrecisionNames.AllNames);
        }
    }
}
