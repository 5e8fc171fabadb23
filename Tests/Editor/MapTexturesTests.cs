using NUnit.Framework;
using UnityEngine;

namespace GPUAnimBaker.Editor.Tests
{
    // Unity-only: runs in the Unity Test Runner (EditMode); compiled offline against the stubs.
    public class MapTexturesTests
    {
        Texture2D texture;

        [TearDown]
        public void TearDown()
        {
            if (texture != null) Object.DestroyImmediate(texture);
        }

        static LayoutPlan Plan(Precision precision, int vertices, int maxWidth) =>
            LayoutPlan.Create("Model", precision, Layout.Atlas, vertices, maxWidth, LayoutPlan.DefaultMaxHeight, new[] { "Clip" }, new[] { 4 });

        [Test]
        public void Create_Rgb24OneRowPerFrame_LinearBilinearClampedNoMipmaps()
        {
            var plan = Plan(Precision.Rgb24, 8, 2048);
            texture = MapTextures.Create(plan.Maps[0], plan, 0, new byte[8 * 4 * 3]);
            Assert.AreEqual(TextureFormat.RGB24, texture.format);
            Assert.AreEqual(1, texture.mipmapCount);
            Assert.AreEqual(FilterMode.Bilinear, texture.filterMode);
            Assert.AreEqual(TextureWrapMode.Clamp, texture.wrapMode);
            Assert.AreEqual("Model_Atlas_AnimMap_RGB24", texture.name);
        }

        [Test]
        public void Create_SavedNotReadable_UnlessKeepReadable()
        {
            var plan = Plan(Precision.Rgb24, 8, 2048);
            texture = MapTextures.Create(plan.Maps[0], plan, 0, new byte[8 * 4 * 3]);
            Assert.AreEqual(false, ReadWriteFlag.Get(texture));
            Object.DestroyImmediate(texture);
            texture = MapTextures.Create(plan.Maps[0], plan, 0, new byte[8 * 4 * 3], keepReadable: true);
            Assert.AreEqual(true, ReadWriteFlag.Get(texture));
        }

        [Test]
        public void Create_WrappedHalf_PointFiltered()
        {
            var plan = Plan(Precision.Half, 8, 4);
            texture = MapTextures.Create(plan.Maps[0], plan, 0, new byte[4 * 8 * 8]);
            Assert.AreEqual(TextureFormat.RGBAHalf, texture.format);
            Assert.AreEqual(FilterMode.Point, texture.filterMode);
        }
    }
}
