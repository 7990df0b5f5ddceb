// image_oiio.cc -- image_oiio.so: the extern "C" shim over OpenImageIO.
//
// The project's only C++. It is a separate shared module so that the core
// loads OpenImageIO only when a file is touched (see image.h). The ABI is
// core/modules/image_module.h: one exported function returning a table of C
// function pointers. No exception leaves this file: every entry point
// catches everything and turns it into -1 plus a one-line message.
//
// image.c has validated every argument before calling in, so the checks
// here are about what only OpenImageIO can tell: the file's header, its
// format, its pixels.

#include "image_module.h"

// Float to 8-bit as image.h promises, done here rather than by OpenImageIO
// so the bytes of a written file do not depend on its conversion rules.
#include "float_u8.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using OIIO::ImageBuf;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::ROI;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

// Messages must stay on one line (error.h), but OpenImageIO's may span
// several: newlines become "; ", other control characters spaces.
void one_line(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' '))
        s[--n] = '\0';
    std::string flat;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '\n')
            flat += "; ";
        else if (c < 0x20 || c == 0x7f)
            flat += ' ';
        else
            flat += (char)c;
    }
    snprintf(s, SCN_ERROR_SIZE, "%s", flat.c_str());
}

__attribute__((format(printf, 2, 3))) int fail(struct scn_error *err, const char *fmt, ...)
{
    if (!err)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    one_line(err->message);
    return -1;
}

// OpenImageIO keeps a per-thread error string that grows until it is read;
// reading it here after every failure keeps it from piling up and from
// leaking into the next, unrelated message.
std::string global_error(void)
{
    std::string e = OIIO::geterror();
    return e.empty() ? std::string("unknown OpenImageIO error") : e;
}

size_t pixel_count(const struct scn_image *img)
{
    return (size_t)img->width * (size_t)img->height;
}

// An ImageBuf over the image's own memory (no copy). Only ever read
// through when `img` is const; the cast is the price of ImageBuf's
// constructor, which takes a writable pointer.
ImageBuf wrap(const struct scn_image *img)
{
    ImageSpec spec(img->width, img->height, 4, img->is_float ? TypeDesc::FLOAT : TypeDesc::UINT8);
    void *mem = img->is_float ? (void *)img->pixelsf : (void *)img->pixels8;
    return ImageBuf(spec, mem);
}

// Widen what was read into the first `n` channels of each RGBA pixel.
template<typename T> void expand_to_rgba(T *p, size_t count, int n, T one)
{
    for (size_t i = 0; i < count; i++, p += 4) {
        switch (n) {
        case 1: p[1] = p[0]; p[2] = p[0]; p[3] = one; break;
        case 2: p[3] = p[1]; p[1] = p[0]; p[2] = p[0]; break;
        case 3: p[3] = one; break;
        default: break;
        }
    }
}

// path: the file, or with `proxy` the name whose extension picks the
// format of the bytes the proxy serves (OpenImageIO's IOProxy).
int read_impl(const char *path, bool as_float, int max_side, const struct scn_image_host *host,
              struct scn_image *out, struct scn_error *err,
              OIIO::Filesystem::IOProxy *proxy = nullptr)
{
    // Pixels as stored: OpenImageIO would otherwise premultiply the colour
    // of formats with straight alpha (PNG, TGA, ...) by their alpha.
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // With a configuration, OpenImageIO 2.4's readers take the proxy from
    // it ("oiio:ioproxy"), not from open()'s argument (measured: given only
    // as the argument, the JPEG reader looks for a file of that name).
    void *proxy_ptr = proxy;
    if (proxy)
        config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy_ptr);
    auto in = ImageInput::open(path, &config, proxy);
    if (!in) {
        std::string why = global_error();
        return fail(err, "%s: cannot open: %s", path, why.c_str());
    }
    const ImageSpec &spec = in->spec();
    if (spec.deep)
        return fail(err, "%s: deep images are not supported", path);
    if (spec.depth > 1)
        return fail(err, "%s: volume images (depth %d) are not supported", path, spec.depth);
    if (spec.nchannels < 1)
        return fail(err, "%s: the image has no channels", path);
    if (spec.width < 1 || spec.height < 1)
        return fail(err, "%s: empty image (%dx%d)", path, spec.width, spec.height);
    if (spec.width > max_side || spec.height > max_side)
        return fail(err, "%s: %dx%d exceeds the %d limit", path, spec.width, spec.height,
                    max_side);

    struct scn_image img = {};
    if (host->alloc(&img, spec.width, spec.height, as_float, err) != 0) {
        std::string why = err ? err->message : "";
        return fail(err, "%s: %s", path, why.c_str());
    }
    // Rows come top first (OpenImageIO's order, that of the file); read
    // straight into RGBA with a 4-channel stride, then widen in place.
    int n = spec.nchannels < 4 ? spec.nchannels : 4;
    size_t elem = as_float ? sizeof(float) : sizeof(uint8_t);
    void *mem = as_float ? (void *)img.pixelsf : (void *)img.pixels8;
    bool ok = false;
    try {
        ok = in->read_image(0, 0, 0, n, as_float ? TypeDesc::FLOAT : TypeDesc::UINT8, mem,
                            (OIIO::stride_t)(4 * elem));
    } catch (...) {
        host->free(&img);
        throw;
    }
    // read_image() reports success for some damaged files while leaving an
    // error behind: libtiff's short strip of a truncated TIFF, libjpeg's
    // "Premature end of JPEG file" (the rest filled with grey). An error
    // left after the read, or by close(), means the pixels are incomplete.
    std::string why = in->geterror();
    if (ok && why.empty() && !in->close()) {
        ok = false;
        why = in->geterror();
    }
    if (!ok || !why.empty()) {
        OIIO::geterror();
        host->free(&img);
        return fail(err, "%s: cannot read the pixels: %s", path,
                    why.empty() ? "corrupt or truncated file" : why.c_str());
    }
    if (as_float)
        expand_to_rgba(img.pixelsf, pixel_count(&img), n, 1.0f);
    else
        expand_to_rgba(img.pixels8, pixel_count(&img), n, (uint8_t)255);
    *out = img;
    return 0;
}

int probe_impl(const char *path, int *width, int *height, struct scn_error *err)
{
    auto in = ImageInput::open(path);
    if (!in) {
        std::string why = global_error();
        return fail(err, "%s: cannot open: %s", path, why.c_str());
    }
    const ImageSpec &spec = in->spec();
    if (spec.width < 1 || spec.height < 1)
        return fail(err, "%s: empty image (%dx%d)", path, spec.width, spec.height);
    *width = spec.width;
    *height = spec.height;
    in->close();
    OIIO::geterror();
    return 0;
}

// Formats whose pixels are float: written as float (EXR as half).
bool float_format(const char *oiio_name)
{
    return strcmp(oiio_name, "openexr") == 0 || strcmp(oiio_name, "hdr") == 0;
}

// The writer for format_name's extension, if it can encode into memory: a
// format that cannot write through an I/O proxy would write the file
// itself, unchecked.
std::unique_ptr<ImageOutput> memory_writer(const char *format_name, struct scn_error *err)
{
    auto out = ImageOutput::create(format_name);
    if (!out) {
        OIIO::geterror();
        const char *dot = strrchr(format_name, '.');
        fail(err, "no image format for the extension '%s'", dot ? dot : "");
        return nullptr;
    }
    if (!out->supports("ioproxy")) {
        fail(err, "the %s writer cannot encode into memory", out->format_name());
        return nullptr;
    }
    // OpenImageIO's "null" format writes nothing: no file a user wants.
    if (strcmp(out->format_name(), "null") == 0) {
        fail(err, "the null format writes no image");
        return nullptr;
    }
    return out;
}

// The format's own compression setting for a level 0..9 (image.h,
// scn_encode_options): PNG's zlib level; EXR none, rle, then zip at that
// level; JPEG and WebP a quality that falls as the level rises.
void set_compression(ImageSpec &spec, const char *oiio_name, int level)
{
    if (level < 0)
        return;
    if (strcmp(oiio_name, "png") == 0) {
        spec.attribute("png:compressionLevel", level);
        // libpng's adaptive row filter tries all five filters on every row:
        // on an 800x600 frame about 13 ms of a level-1 encode's 34 (its
        // deflate about 17). Fast levels take SUB alone (within 2 % of the
        // adaptive size at level 1) and level 0, stored, no filter at all;
        // 4..9 keep the adaptive choice (docs/tradeoffs.md).
        if (level == 0)
            spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
        else if (level <= 3)
            spec.attribute("png:filter", 16); // PNG_FILTER_SUB
    } else if (strcmp(oiio_name, "openexr") == 0) {
        if (level == 0)
            spec.attribute("compression", "none");
        else if (level == 1)
            spec.attribute("compression", "rle");
        else
            spec.attribute("compression", OIIO::Strutil::fmt::format("zip:{}", level));
    } else if (strcmp(oiio_name, "tiff") == 0) {
        spec.attribute("compression", level == 0 ? "none" : "zip");
    } else if (strcmp(oiio_name, "jpeg") == 0 || strcmp(oiio_name, "webp") == 0) {
        spec.attribute("CompressionQuality", 100 - 5 * level);
    }
}

int encode_impl(const char *format_name, const struct scn_image *img, int compression,
                void **bytes, size_t *size, struct scn_error *err)
{
    auto out = memory_writer(format_name, err);
    if (!out)
        return -1;
    bool is_float = float_format(out->format_name());
    bool exr = strcmp(out->format_name(), "openexr") == 0;
    // Formats without alpha (JPEG, PPM, HDR) get RGB: the stride below
    // skips the fourth channel.
    int channels = out->supports("alpha") ? 4 : 3;
    ImageSpec spec(img->width, img->height, channels,
                   exr ? TypeDesc::HALF : is_float ? TypeDesc::FLOAT : TypeDesc::UINT8);
    // Our RGBA is written as it is; without this PNG output would divide
    // the colour by alpha (it takes its input for premultiplied).
    spec.attribute("oiio:UnassociatedAlpha", 1);
    set_compression(spec, out->format_name(), compression);
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    void *proxy_ptr = &proxy;
    spec.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy_ptr);
    // The name only labels messages: with the proxy no file is opened.
    if (!out->open(format_name, spec)) {
        std::string why = out->geterror();
        OIIO::geterror();
        return fail(err, "cannot encode: %s", why.c_str());
    }

    bool ok;
    if (img->is_float && !is_float) {
        std::vector<uint8_t> px(4 * pixel_count(img));
        for (size_t i = 0; i < px.size(); i++)
            px[i] = scn_float_to_u8(img->pixelsf[i]);
        ok = out->write_image(TypeDesc::UINT8, px.data(), 4);
    } else if (img->is_float) {
        ok = out->write_image(TypeDesc::FLOAT, img->pixelsf, 4 * sizeof(float));
    } else {
        // 8-bit into a float format: OpenImageIO scales by 1/255.
        ok = out->write_image(TypeDesc::UINT8, img->pixels8, 4);
    }
    bool closed = out->close();
    if (!ok || !closed || encoded.empty()) {
        std::string why = out->geterror();
        OIIO::geterror();
        return fail(err, "cannot encode: %s", why.empty() ? "encoder failed" : why.c_str());
    }
    void *mem = malloc(encoded.size());
    if (!mem)
        return fail(err, "cannot encode: out of memory (%zu bytes)", encoded.size());
    memcpy(mem, encoded.data(), encoded.size());
    *bytes = mem;
    *size = encoded.size();
    return 0;
}

int format_info_impl(const char *format_name, bool *is_float, struct scn_error *err)
{
    auto out = memory_writer(format_name, err);
    if (!out)
        return -1;
    *is_float = float_format(out->format_name());
    return 0;
}

// OpenImageIO's "extension_list" is "tiff:tif,tiff;png:png;..."; of those
// the extensions whose writer encodes into memory.
int writable_extensions_impl(char *text, size_t size, struct scn_error *err)
{
    std::string list = OIIO::get_string_attribute("extension_list");
    std::vector<std::string> found;
    for (const std::string &entry : OIIO::Strutil::splits(list, ";")) {
        size_t colon = entry.find(':');
        if (colon == std::string::npos)
            continue;
        for (const std::string &ext : OIIO::Strutil::splits(entry.substr(colon + 1), ",")) {
            std::string name = "x." + ext;
            struct scn_error ignored;
            if (memory_writer(name.c_str(), &ignored))
                found.push_back("." + ext);
            OIIO::geterror();
        }
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    std::string joined = OIIO::Strutil::join(found, " ");
    if (joined.size() + 1 > size)
        return fail(err, "the list of image formats is too long");
    memcpy(text, joined.c_str(), joined.size() + 1);
    return 0;
}

int compare_impl(const struct scn_image *a, const struct scn_image *b, double fail_threshold,
                 double warn_threshold, struct scn_image_module_compare *out,
                 struct scn_error *err)
{
    ImageBuf A = wrap(a), B = wrap(b);
    IBA::CompareResults r =
        IBA::compare(A, B, (float)fail_threshold, (float)warn_threshold);
    // r.error is set whenever a pixel fails (2.4), so it cannot tell a
    // failed comparison from a finished one; the buffers' errors can.
    if (A.has_error() || B.has_error()) {
        std::string why = A.has_error() ? A.geterror() : B.geterror();
        OIIO::geterror();
        return fail(err, "comparison failed: %s", why.c_str());
    }
    out->max_error = r.maxerror;
    out->mean_error = r.meanerror;
    out->rms_error = r.rms_error;
    out->psnr = r.PSNR;
    out->max_x = r.maxx;
    out->max_y = r.maxy;
    out->nwarn = (long long)r.nwarn;
    out->nfail = (long long)r.nfail;
    return 0;
}

int buffer_error(const ImageBuf &buf, const char *what, struct scn_error *err)
{
    std::string why = buf.has_error() ? buf.geterror() : global_error();
    OIIO::geterror();
    return fail(err, "%s failed: %s", what, why.c_str());
}

int difference_impl(const struct scn_image *a, const struct scn_image *b, double gain,
                    struct scn_image *out, struct scn_error *err)
{
    ImageBuf A = wrap(a), B = wrap(b);
    ImageSpec fs(a->width, a->height, 4, TypeDesc::FLOAT);
    ImageBuf diff(fs), scaled(fs);
    const float lo[4] = { 0, 0, 0, 0 }, hi[4] = { 1, 1, 1, 1 }, one[1] = { 1 };
    if (!IBA::absdiff(diff, A, B))
        return buffer_error(diff, "absdiff", err);
    if (!IBA::mul(scaled, diff, (float)gain))
        return buffer_error(scaled, "mul", err);
    if (!IBA::clamp(diff, scaled, lo, hi))
        return buffer_error(diff, "clamp", err);
    // An opaque difference: a transparent one would hide itself in viewers.
    if (!IBA::fill(diff, one, ROI(0, a->width, 0, a->height, 0, 1, 3, 4)))
        return buffer_error(diff, "fill", err);

    const float *p = (const float *)diff.localpixels();
    size_t n = 4 * pixel_count(a);
    if (!p)
        return fail(err, "difference: no pixel memory");
    if (out->is_float)
        memcpy(out->pixelsf, p, n * sizeof(float));
    else
        for (size_t i = 0; i < n; i++)
            out->pixels8[i] = scn_float_to_u8(p[i]);
    return 0;
}

int side_by_side_impl(const struct scn_image *images, int count, struct scn_image *out,
                      struct scn_error *err)
{
    ImageBuf sheet = wrap(out);
    // Opaque black where a shorter image leaves room.
    const float black[4] = { 0, 0, 0, 1 };
    if (!IBA::fill(sheet, black))
        return buffer_error(sheet, "fill", err);
    int x = 0;
    for (int i = 0; i < count; i++) {
        ImageBuf src = wrap(&images[i]);
        if (!IBA::paste(sheet, x, 0, 0, 0, src))
            return buffer_error(sheet, "paste", err);
        x += images[i].width;
    }
    return 0;
}

// Every entry point: C in, C out, no exception through.
template<typename F> int guarded(struct scn_error *err, const char *what, F body)
{
    try {
        return body();
    } catch (const std::bad_alloc &) {
        OIIO::geterror();
        return fail(err, "%s: out of memory", what);
    } catch (const std::exception &e) {
        OIIO::geterror();
        return fail(err, "%s: %s", what, e.what());
    } catch (...) {
        OIIO::geterror();
        return fail(err, "%s: unexpected OpenImageIO failure", what);
    }
}

int mod_read(const char *path, bool as_float, int max_side, const struct scn_image_host *host,
             struct scn_image *out, struct scn_error *err)
{
    return guarded(err, path, [&] { return read_impl(path, as_float, max_side, host, out, err); });
}

int mod_read_memory(const void *bytes, size_t size, const char *extension, const char *name,
                    bool as_float, int max_side, const struct scn_image_host *host,
                    struct scn_image *out, struct scn_error *err)
{
    return guarded(err, name, [&] {
        // Only a format whose reader takes an IOProxy can read from memory;
        // the others would open a file of that name instead.
        std::string file = std::string("embedded.") + extension;
        // create() by the bare extension: given a file name it would look
        // for the file.
        auto probe = ImageInput::create(extension);
        if (!probe || !probe->supports("ioproxy"))
            return fail(err, "%s: OpenImageIO cannot read a .%s image from memory", name,
                        extension);
        probe.reset();
        OIIO::Filesystem::IOMemReader reader(bytes, size);
        int rc = read_impl(file.c_str(), as_float, max_side, host, out, err, &reader);
        if (rc != 0 && err) {
            // Its messages name the made-up file: name the image instead.
            std::string m = err->message;
            // Once for read_impl's prefix, again in each decoder message.
            for (size_t at = m.find(file); at != std::string::npos;
                 at = m.find(file, at + strlen(name)))
                m.replace(at, file.size(), name);
            snprintf(err->message, sizeof err->message, "%s", m.c_str());
        }
        return rc;
    });
}

int mod_encode(const char *format_name, const struct scn_image *img, int compression,
               void **bytes, size_t *size, struct scn_error *err)
{
    return guarded(err, "encode", [&] {
        return encode_impl(format_name, img, compression, bytes, size, err);
    });
}

int mod_format_info(const char *format_name, bool *is_float, struct scn_error *err)
{
    return guarded(err, format_name,
                   [&] { return format_info_impl(format_name, is_float, err); });
}

int mod_writable_extensions(char *text, size_t size, struct scn_error *err)
{
    return guarded(err, "formats", [&] { return writable_extensions_impl(text, size, err); });
}

int mod_compare(const struct scn_image *a, const struct scn_image *b, double fail_threshold,
                double warn_threshold, struct scn_image_module_compare *out,
                struct scn_error *err)
{
    return guarded(err, "compare", [&] {
        return compare_impl(a, b, fail_threshold, warn_threshold, out, err);
    });
}

int mod_difference(const struct scn_image *a, const struct scn_image *b, double gain,
                   struct scn_image *out, struct scn_error *err)
{
    return guarded(err, "difference", [&] { return difference_impl(a, b, gain, out, err); });
}

int mod_side_by_side(const struct scn_image *images, int count, struct scn_image *out,
                     struct scn_error *err)
{
    return guarded(err, "side by side",
                   [&] { return side_by_side_impl(images, count, out, err); });
}

int mod_probe(const char *path, int *width, int *height, struct scn_error *err)
{
    return guarded(err, path, [&] { return probe_impl(path, width, height, err); });
}

const struct scn_image_module table = {
    SCN_IMAGE_MODULE_ABI, mod_read,         mod_encode, mod_compare,
    mod_difference,       mod_side_by_side, mod_probe,  mod_format_info,
    mod_writable_extensions, mod_read_memory,
};

} // namespace

extern "C" const struct scn_image_module *scn_image_module_v1(void)
{
    return &table;
}
