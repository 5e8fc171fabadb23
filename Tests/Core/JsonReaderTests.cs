using System.Text;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class JsonReaderTests
    {
        [Test]
        public void Parse_KeepsKeysInOrderAndPositions()
        {
            var root = JsonReader.Parse("{\n  \"b\": [1, 2.5e3, -0],\n  \"a\": {\"t\": true, \"n\": null, \"s\": \"x\\u00e9\\n\"}\n}");
            Assert.AreEqual(JsonKind.Object, root.Kind);
            Assert.AreEqual("b", root.Members[0].Key);
            Assert.AreEqual("a", root.Members[1].Key);
            var b = root["b"];
            Assert.AreEqual(2, b.Line);
            Assert.AreEqual(8, b.Column);
            Assert.AreEqual(2500.0, b.Items[1].Number);
            Assert.IsTrue(b.Items[0].IsIntegerText);
            Assert.IsFalse(b.Items[1].IsIntegerText);
            Assert.AreEqual(3, root["a"]["t"].Line);
            Assert.IsTrue(root["a"]["t"].Boolean);
            Assert.AreEqual(JsonKind.Null, root["a"]["n"].Kind);
            Assert.AreEqual("xé\n", root["a"]["s"].Text);
            Assert.IsNull(root["missing"]);
        }

        [Test]
        public void Parse_SkipsAByteOrderMark()
        {
            var bytes = new byte[] { 0xEF, 0xBB, 0xBF }; 
            var text = Encoding.UTF8.GetBytes("{\"a\": 1}");
            var all = new byte[bytes.Length + text.Length];
            bytes.CopyTo(all, 0);
            text.CopyTo(all, bytes.Length);
            Assert.AreEqual("1", JsonReader.Parse(all)["a"].Text);
        }

        [Test]
        public void Parse_NumberBeyondDoubleKeepsItsText()
        {
            var value = JsonReader.Parse("[1e400]").Items[0];
            Assert.AreEqual("1e400", value.Text);
            Assert.IsTrue(double.IsInfinity(value.Number));
        }

        [TestCase("", 1, 1, "the file is empty")]
        [TestCase("   \n  ", 2, 3, "the file is empty")]
        [TestCase("{\"a\": 1,}", 1, 9, "trailing comma")]
        [TestCase("[1, 2,]", 1, 7, "trailing comma")]
        [TestCase("{\"a\": 1, // note\n}", 1, 10, "JSON has no comments")]
        [TestCase("/* c */ {}", 1, 1, "JSON has no comments")]
        [TestCase("{\"a\": 1, \"a\": 2}", 1, 10, "the key \"a\" appears twice")]
        [TestCase("{\"a\": yes}", 1, 7, "unexpected word 'yes'; strings need double quotes")]
        [TestCase("{\"a\": 01}", 1, 7, "cannot start with 0")]
        [TestCase("{\"a\": 1.}", 1, 9, "digit after '.'")]
        [TestCase("{\"a\": \"x", 1, 9, "a string is not closed")]
        [TestCase("{\"a\": \"x\ny\"}", 1, 9, "line break")]
        [TestCase("{\"a\": 1} x", 1, 10, "unexpected text after the document")]
        [TestCase("{\"a\" 1}", 1, 6, "expected ':'")]
        [TestCase("[1 2]", 1, 4, "expected ',' or ']'")]
        [TestCase("{\"a\": \"\\q\"}", 1, 8, "unknown escape")]
        [TestCase("{\"a\": [", 1, 8, "the document ends too early")]
        [TestCase("NaN", 1, 1, "unexpected word 'NaN'")]
        public void Parse_RefusesWhatIsNotJson(string text, int line, int column, string message)
        {
            var e = Assert.Throws<JsonFormatException>(() => JsonReader.Parse(text));
            StringAssert.Contains(message, e.Message);
            Assert.AreEqual(line, e.Line, "line");
            Assert.AreEqual(column, e.Column, "column");
        }

        [Test]
        public void Parse_RefusesDeepNestingWithAMessage()
        {
            var e = Assert.Throws<JsonFormatException>(() => JsonReader.Parse(new string('[', 100000)));
            StringAssert.Contains("nests deeper than 64", e.Message);
            Assert.AreEqual("1", JsonReader.Parse(new string('[', 64) + "1" + new string(']', 64)).Items[0].Items[0].Items[0].Items[0].Items.Count.ToString());
        }

        [Test]
        public void Parse_RefusesBytesThatAreNotUtf8()
        {
            var e = Assert.Throws<JsonFormatException>(() => JsonReader.Parse(new byte[] { (byte)'{', 0xD8, 0xD9, (byte)'}' }));
            StringAssert.Contains("not UTF-8", e.Message);
        }

        [Test]
        public void Describe_ShowsTheValueAsWritten()
        {
            var root = JsonReader.Parse("[\"yes\", 2048.5, {}, [], null, true]");
            Assert.AreEqual(new[] { "\"yes\"", "2048.5", "an object", "an array", "null", "true" },
                root.Items.ConvertAll(v => v.Describe()).ToArray());
        }
    }
}
