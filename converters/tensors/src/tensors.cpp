#include "vmrd/tensors/tensors.hpp"

#include <H5Cpp.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vmrd/classes.hpp"
#include "vmrd/dataset.hpp"
#include "vmrd/error.hpp"
#include "vmrd/grasp_io.hpp"
#include "vmrd/image_sets.hpp"
#include "vmrd/relation_graph.hpp"
#include "vmrd/xml_io.hpp"

namespace vmrd {

cv::Mat tensor_image(const cv::Mat& bgr, int size) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("tensor_image: an 8-bit, 3-channel picture is needed");
  if (size < 1) throw std::invalid_argument("tensor_image: size below 1");
  cv::Mat resized;
  const bool shrink = bgr.cols >= size && bgr.rows >= size;
  cv::resize(bgr, resized, cv::Size(size, size), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat rgb;
  cv::cvtColor(resized, rgb, cv::COLOR_BGR2RGB);
  return rgb.isContinuous() ? rgb : rgb.clone();
}

namespace {

namespace fs = std::filesystem;

// HDF5 prints its error stack on stderr by default; the messages go into exceptions instead.
void quiet_hdf5() {
  static const bool done = [] {
    H5::Exception::dontPrint();
    return true;
  }();
  (void)done;
}

H5::StrType string_type() {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  return type;
}

// An extendible dataset of rows (dims {rows, inner...}) to which rows are appended.
class Appender {
 public:
  Appender(H5::H5File& file, const char* name, const H5::DataType& type, std::vector<hsize_t> inner,
           hsize_t chunk_rows, bool compress)
      : type_(type), inner_(std::move(inner)) {
    std::vector<hsize_t> dims = {0}, max = {H5S_UNLIMITED}, chunk = {chunk_rows};
    for (hsize_t d : inner_) {
      dims.push_back(d);
      max.push_back(d);
      chunk.push_back(d);
    }
    const int rank = static_cast<int>(dims.size());
    H5::DSetCreatPropList plist;
    plist.setChunk(rank, chunk.data());
    if (compress) {
      plist.setShuffle();
      plist.setDeflate(4);
    }
    dataset_ = file.createDataSet(name, type_, H5::DataSpace(rank, dims.data(), max.data()), plist);
  }

  void append(const void* data, hsize_t rows) {
    if (rows == 0) return;
    std::vector<hsize_t> dims = {rows_ + rows}, start = {rows_}, count = {rows};
    for (hsize_t d : inner_) {
      dims.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    dataset_.extend(dims.data());
    H5::DataSpace file_space = dataset_.getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
    H5::DataSpace memory_space(static_cast<int>(count.size()), count.data());
    dataset_.write(data, type_, memory_space, file_space);
    rows_ += rows;
  }

 private:
  H5::DataSet dataset_;
  H5::DataType type_;
  std::vector<hsize_t> inner_;
  hsize_t rows_ = 0;
};

void write_string_attribute(H5::H5File& file, const char* name, const std::string& value) {
  const H5::StrType type = string_type();
  H5::Attribute attr = file.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  attr.write(type, value);
}

void write_int_attribute(H5::H5File& file, const char* name, std::int32_t value) {
  H5::Attribute attr =
      file.createAttribute(name, H5::PredType::NATIVE_INT32, H5::DataSpace(H5S_SCALAR));
  attr.write(H5::PredType::NATIVE_INT32, &value);
}

void write_strings_attribute(H5::H5File& file, const char* name,
                             const std::vector<std::string>& values) {
  const H5::StrType type = string_type();
  const hsize_t n = values.size();
  H5::Attribute attr = file.createAttribute(name, type, H5::DataSpace(1, &n));
  std::vector<const char*> pointers;
  for (const std::string& v : values) pointers.push_back(v.c_str());
  if (n > 0) attr.write(type, pointers.data());
}

// The per-image data of up to one batch of images, before it is appended.
struct Pending {
  std::vector<std::string> ids;
  std::vector<std::int32_t> widths, heights;
  std::vector<std::int64_t> object_ends, relation_ends, grasp_ends;
  std::vector<float> boxes;
  std::vector<std::int32_t> classes, indices;
  std::vector<std::uint8_t> difficult;
  std::vector<std::int8_t> relations;
  std::vector<float> grasps;
  std::vector<std::int32_t> grasp_objects, grasp_indices;

  void clear() { *this = Pending{}; }
};

struct Writer {
  Appender images, ids, widths, heights;
  Appender object_offsets, boxes, classes, indices, difficult;
  Appender relation_offsets, relations;
  Appender grasp_offsets, grasps, grasp_objects, grasp_indices;

  Writer(H5::H5File& f, hsize_t size, bool z)
      : images(f, "images", H5::PredType::NATIVE_UINT8, {size, size, 3}, 1, z),
        ids(f, "ids", string_type(), {}, 1024, z),
        widths(f, "widths", H5::PredType::NATIVE_INT32, {}, 4096, z),
        heights(f, "heights", H5::PredType::NATIVE_INT32, {}, 4096, z),
        object_offsets(f, "object_offsets", H5::PredType::NATIVE_INT64, {}, 4096, z),
        boxes(f, "boxes", H5::PredType::NATIVE_FLOAT, {4}, 4096, z),
        classes(f, "classes", H5::PredType::NATIVE_INT32, {}, 4096, z),
        indices(f, "indices", H5::PredType::NATIVE_INT32, {}, 4096, z),
        difficult(f, "difficult", H5::PredType::NATIVE_UINT8, {}, 4096, z),
        relation_offsets(f, "relation_offsets", H5::PredType::NATIVE_INT64, {}, 4096, z),
        relations(f, "relations", H5::PredType::NATIVE_INT8, {}, 16384, z),
        grasp_offsets(f, "grasp_offsets", H5::PredType::NATIVE_INT64, {}, 4096, z),
        grasps(f, "grasps", H5::PredType::NATIVE_FLOAT, {4, 2}, 2048, z),
        grasp_objects(f, "grasp_objects", H5::PredType::NATIVE_INT32, {}, 4096, z),
        grasp_indices(f, "grasp_indices", H5::PredType::NATIVE_INT32, {}, 4096, z) {
    const std::int64_t zero = 0;
    object_offsets.append(&zero, 1);
    relation_offsets.append(&zero, 1);
    grasp_offsets.append(&zero, 1);
  }

  void flush(const Pending& p) {
    std::vector<const char*> id_pointers;
    for (const std::string& id : p.ids) id_pointers.push_back(id.c_str());
    ids.append(id_pointers.data(), id_pointers.size());
    widths.append(p.widths.data(), p.widths.size());
    heights.append(p.heights.data(), p.heights.size());
    object_offsets.append(p.object_ends.data(), p.object_ends.size());
    boxes.append(p.boxes.data(), p.boxes.size() / 4);
    classes.append(p.classes.data(), p.classes.size());
    indices.append(p.indices.data(), p.indices.size());
    difficult.append(p.difficult.data(), p.difficult.size());
    relation_offsets.append(p.relation_ends.data(), p.relation_ends.size());
    relations.append(p.relations.data(), p.relations.size());
    grasp_offsets.append(p.grasp_ends.data(), p.grasp_ends.size());
    grasps.append(p.grasps.data(), p.grasps.size() / 8);
    grasp_objects.append(p.grasp_objects.data(), p.grasp_objects.size());
    grasp_indices.append(p.grasp_indices.data(), p.grasp_indices.size());
  }
};

// The image of `id`, RGB, size x size, continuous.
cv::Mat load_image(const fs::path& root, const std::string& id, int size, int& width, int& height) {
  const fs::path path = image_path(root, id);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw ParseError(path.string(), 0, 0, "cannot read the image: No such file or directory");
  }
  cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw ParseError(path.string(), 0, 0, "cannot decode the image");
  width = bgr.cols;
  height = bgr.rows;
  return tensor_image(bgr, size);
}

void add_image(const fs::path& root, const std::string& id, const std::vector<std::string>& names,
               int size, Writer& writer, Pending& p, TensorExportSummary& summary) {
  const Annotation a = read_annotation(annotation_path(root, id));
  std::vector<Grasp> grasps;
  const fs::path gpath = grasp_path(root, id);
  std::error_code ec;
  if (fs::exists(gpath, ec)) grasps = read_grasps(gpath);
  int width = 0, height = 0;
  const cv::Mat image = load_image(root, id, size, width, height);
  writer.images.append(image.data, 1);

  const double w = width, h = height;
  p.ids.push_back(id);
  p.widths.push_back(width);
  p.heights.push_back(height);
  for (const Object& o : a.objects) {
    p.boxes.push_back(static_cast<float>((o.box.xmin - 1) / w));
    p.boxes.push_back(static_cast<float>((o.box.ymin - 1) / h));
    p.boxes.push_back(static_cast<float>(o.box.xmax / w));
    p.boxes.push_back(static_cast<float>(o.box.ymax / h));
    p.classes.push_back(class_position(names, o.name));
    p.indices.push_back(o.index);
    p.difficult.push_back(o.difficult ? 1 : 0);
  }
  const RelationGraph graph = build_relation_graph(a);
  const std::size_t n = graph.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      p.relations.push_back(i == j ? std::int8_t{0} : static_cast<std::int8_t>(graph.at(i, j)));
    }
  }
  for (const Grasp& g : grasps) {
    for (const Point& c : g.corners) {
      p.grasps.push_back(static_cast<float>(c.x / w));
      p.grasps.push_back(static_cast<float>(c.y / h));
    }
    std::int32_t position = -1;
    for (std::size_t k = 0; k < a.objects.size(); ++k) {
      if (a.objects[k].index == g.object_index) {
        position = static_cast<std::int32_t>(k);
        break;
      }
    }
    p.grasp_objects.push_back(position);
    p.grasp_indices.push_back(g.object_index);
  }
  summary.images += 1;
  summary.objects += a.objects.size();
  summary.relations += n * n;
  summary.grasps += grasps.size();
  p.object_ends.push_back(static_cast<std::int64_t>(summary.objects));
  p.relation_ends.push_back(static_cast<std::int64_t>(summary.relations));
  p.grasp_ends.push_back(static_cast<std::int64_t>(summary.grasps));
}

std::string errno_text() {
  return std::strerror(errno);
}

// A new empty file next to `output`, with the mode a new file gets.
std::string make_temporary(const fs::path& output) {
  fs::path dir = output.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = ".";
  name += output.filename().string();
  name += ".tmp.XXXXXX";
  std::string tmpl = (dir / name).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw std::runtime_error(output.string() + ": cannot write: " + errno_text());
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const int rc = ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  if (rc != 0) {
    ::unlink(tmpl.c_str());
    throw std::runtime_error(output.string() + ": cannot write: " + errno_text());
  }
  return tmpl;
}

TensorExportSummary write_tensors(const fs::path& root, const std::string& tmp,
                                  const std::vector<std::string>& ids,
                                  const std::vector<std::string>& names,
                                  const TensorExportOptions& options) {
  TensorExportSummary summary;
  H5::H5File file(tmp, H5F_ACC_TRUNC);
  write_string_attribute(file, "format", kTensorFormat);
  write_int_attribute(file, "format_version", kTensorFormatVersion);
  write_strings_attribute(file, "class_names", names);
  write_int_attribute(file, "image_size", options.size);
  write_string_attribute(file, "split", options.split);
  write_int_attribute(file, "compress", options.compress ? 1 : 0);
  write_string_attribute(file, "source", root.string());
  write_string_attribute(file, "channels", "RGB");
  write_string_attribute(file, "interpolation", "area (linear when enlarging)");
  write_string_attribute(file, "box_convention",
                         "x0=(xmin-1)/width y0=(ymin-1)/height x1=xmax/width y1=ymax/height");
  Writer writer(file, static_cast<hsize_t>(options.size), options.compress);
  Pending pending;
  const std::size_t batch = std::max<std::size_t>(1, options.batch);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    add_image(root, ids[k], names, options.size, writer, pending, summary);
    if (pending.ids.size() >= batch) {
      writer.flush(pending);
      pending.clear();
      if (options.progress) options.progress(k + 1, ids.size());
    }
  }
  writer.flush(pending);
  file.close();
  if (options.progress) options.progress(ids.size(), ids.size());
  return summary;
}

}  // namespace

TensorExportSummary export_tensors(const fs::path& root, const fs::path& output,
                                   const TensorExportOptions& options) {
  quiet_hdf5();
  if (options.size < 1 || options.size > 4096) {
    throw std::invalid_argument("the image size must be in 1..4096, not " +
                                std::to_string(options.size));
  }
  std::error_code ec;
  if (fs::exists(output, ec) && !options.force) {
    throw std::runtime_error(output.string() + ": exists (use --force to replace it)");
  }
  const std::vector<std::string> ids = options.split.empty()
                                           ? list_annotation_ids(root)
                                           : read_split_ids(image_set_path(root, options.split));
  const std::vector<std::string> names = load_class_list(root);
  const std::string tmp = make_temporary(output);
  TensorExportSummary summary;
  try {
    try {
      summary = write_tensors(root, tmp, ids, names, options);
    } catch (const H5::Exception& e) {
      throw std::runtime_error(output.string() + ": cannot write: " + e.getDetailMsg());
    }
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      const std::string why = errno_text();
      if (fd >= 0) ::close(fd);
      throw std::runtime_error(output.string() + ": cannot write: " + why);
    }
    ::close(fd);
    if (::rename(tmp.c_str(), output.c_str()) != 0) {
      throw std::runtime_error(output.string() + ": cannot write: " + errno_text());
    }
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  return summary;
}

// ---- Reading ----

struct TensorFile::Impl {
  fs::path path;
  H5::H5File file;
  H5::DataSet images, ids, widths, heights;
  H5::DataSet object_offsets, boxes, classes, indices, difficult;
  H5::DataSet relation_offsets, relations;
  H5::DataSet grasp_offsets, grasps, grasp_objects, grasp_indices;
  std::size_t count = 0;
  int image_size = 0;
  std::vector<std::string> class_names;
  std::string split;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path.string() + ": " + what);
  }

  H5::DataSet dataset(const char* name) const {
    if (!file.nameExists(name)) fail(std::string("not a vmrd-tensors file: no dataset ") + name);
    return file.openDataSet(name);
  }

  // Rows [first, first + rows) of a dataset, with every inner dimension, as T.
  template <typename T>
  std::vector<T> read_rows(const H5::DataSet& ds, const H5::DataType& type, hsize_t first,
                           hsize_t rows) const {
    H5::DataSpace file_space = ds.getSpace();
    const int rank = file_space.getSimpleExtentNdims();
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    file_space.getSimpleExtentDims(dims.data());
    if (first + rows > dims[0]) fail("dataset " + ds.getObjName() + " is shorter than its offsets");
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = first;
    count[0] = rows;
    std::size_t elements = 1;
    for (hsize_t c : count) elements *= static_cast<std::size_t>(c);
    std::vector<T> out(elements);
    if (elements == 0) return out;
    file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
    H5::DataSpace memory_space(rank, count.data());
    ds.read(out.data(), type, memory_space, file_space);
    return out;
  }

  std::vector<std::string> read_ids(hsize_t first, hsize_t rows) const {
    const H5::StrType type = string_type();
    H5::DataSpace file_space = ids.getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, &rows, &first);
    H5::DataSpace memory_space(1, &rows);
    std::vector<char*> raw(static_cast<std::size_t>(rows), nullptr);
    ids.read(raw.data(), type, memory_space, file_space);
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    H5::DataSet::vlenReclaim(raw.data(), type, memory_space);
    return out;
  }
};

TensorFile::TensorFile() = default;
TensorFile::TensorFile(const fs::path& path) {
  open(path);
}
TensorFile::~TensorFile() = default;
TensorFile::TensorFile(TensorFile&&) noexcept = default;
TensorFile& TensorFile::operator=(TensorFile&&) noexcept = default;

void TensorFile::open(const fs::path& path) {
  quiet_hdf5();
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  std::error_code ec;
  if (!fs::exists(path, ec)) impl->fail("cannot open: No such file or directory");
  try {
    if (!H5::H5File::isHdf5(path.string())) impl->fail("not a vmrd-tensors file (not HDF5)");
    impl->file.openFile(path.string(), H5F_ACC_RDONLY);
    H5::H5File& f = impl->file;
    if (!f.attrExists("format")) impl->fail("not a vmrd-tensors file: no format attribute");
    std::string format;
    {
      H5::Attribute attr = f.openAttribute("format");
      attr.read(attr.getStrType(), format);
    }
    if (format != kTensorFormat) {
      impl->fail("not a vmrd-tensors file: format is \"" + format + "\"");
    }
    if (!f.attrExists("format_version")) {
      impl->fail("not a vmrd-tensors file: no format_version attribute");
    }
    std::int32_t version = 0;
    f.openAttribute("format_version").read(H5::PredType::NATIVE_INT32, &version);
    if (version != kTensorFormatVersion) {
      impl->fail("vmrd-tensors format version " + std::to_string(version) +
                 " is not supported (this reader reads version " +
                 std::to_string(kTensorFormatVersion) + ")");
    }
    std::int32_t size = 0;
    f.openAttribute("image_size").read(H5::PredType::NATIVE_INT32, &size);
    impl->image_size = size;
    {
      H5::Attribute attr = f.openAttribute("split");
      attr.read(attr.getStrType(), impl->split);
    }
    {
      H5::Attribute attr = f.openAttribute("class_names");
      H5::DataSpace space = attr.getSpace();
      const auto n = static_cast<std::size_t>(space.getSimpleExtentNpoints());
      if (n > 0) {
        const H5::StrType type = string_type();
        std::vector<char*> raw(n, nullptr);
        attr.read(type, raw.data());
        for (char* s : raw) impl->class_names.emplace_back(s ? s : "");
        H5::DataSet::vlenReclaim(raw.data(), type, space);
      }
    }
    impl->images = impl->dataset("images");
    impl->ids = impl->dataset("ids");
    impl->widths = impl->dataset("widths");
    impl->heights = impl->dataset("heights");
    impl->object_offsets = impl->dataset("object_offsets");
    impl->boxes = impl->dataset("boxes");
    impl->classes = impl->dataset("classes");
    impl->indices = impl->dataset("indices");
    impl->difficult = impl->dataset("difficult");
    impl->relation_offsets = impl->dataset("relation_offsets");
    impl->relations = impl->dataset("relations");
    impl->grasp_offsets = impl->dataset("grasp_offsets");
    impl->grasps = impl->dataset("grasps");
    impl->grasp_objects = impl->dataset("grasp_objects");
    impl->grasp_indices = impl->dataset("grasp_indices");
    hsize_t n = 0;
    impl->ids.getSpace().getSimpleExtentDims(&n);
    impl->count = static_cast<std::size_t>(n);
  } catch (const H5::Exception& e) {
    impl->fail("cannot read: " + e.getDetailMsg());
  }
  impl_ = std::move(impl);
}

std::size_t TensorFile::size() const {
  return impl_ ? impl_->count : 0;
}

int TensorFile::image_size() const {
  return impl_ ? impl_->image_size : 0;
}

const std::vector<std::string>& TensorFile::classes() const {
  static const std::vector<std::string> none;
  return impl_ ? impl_->class_names : none;
}

const std::string& TensorFile::split() const {
  static const std::string none;
  return impl_ ? impl_->split : none;
}

TensorSample TensorFile::sample(std::size_t i) const {
  TensorBatch b = batch(i, 1);
  return std::move(b.samples.front());
}

TensorBatch TensorFile::batch(std::size_t first, std::size_t count) const {
  if (!impl_) throw std::logic_error("TensorFile::batch: no file is open");
  const Impl& m = *impl_;
  if (first > m.count || count > m.count - first) {
    throw std::out_of_range(m.path.string() + ": images " + std::to_string(first) + ".." +
                            std::to_string(first + count) + " asked for, the file has " +
                            std::to_string(m.count));
  }
  TensorBatch out;
  out.first = first;
  if (count == 0) return out;
  try {
    using H5::PredType;
    const hsize_t f = first, c = count;
    const auto oo = m.read_rows<std::int64_t>(m.object_offsets, PredType::NATIVE_INT64, f, c + 1);
    const auto ro = m.read_rows<std::int64_t>(m.relation_offsets, PredType::NATIVE_INT64, f, c + 1);
    const auto go = m.read_rows<std::int64_t>(m.grasp_offsets, PredType::NATIVE_INT64, f, c + 1);
    for (std::size_t k = 0; k < count; ++k) {
      if (oo[k + 1] < oo[k] || ro[k + 1] < ro[k] || go[k + 1] < go[k] || oo[0] < 0 || ro[0] < 0 ||
          go[0] < 0) {
        m.fail("offsets that decrease");
      }
    }
    const auto o0 = static_cast<hsize_t>(oo[0]), on = static_cast<hsize_t>(oo[count] - oo[0]);
    const auto r0 = static_cast<hsize_t>(ro[0]), rn = static_cast<hsize_t>(ro[count] - ro[0]);
    const auto g0 = static_cast<hsize_t>(go[0]), gn = static_cast<hsize_t>(go[count] - go[0]);
    const auto pixels = m.read_rows<std::uint8_t>(m.images, PredType::NATIVE_UINT8, f, c);
    const auto ids = m.read_ids(f, c);
    const auto widths = m.read_rows<std::int32_t>(m.widths, PredType::NATIVE_INT32, f, c);
    const auto heights = m.read_rows<std::int32_t>(m.heights, PredType::NATIVE_INT32, f, c);
    const auto boxes = m.read_rows<float>(m.boxes, PredType::NATIVE_FLOAT, o0, on);
    const auto classes = m.read_rows<std::int32_t>(m.classes, PredType::NATIVE_INT32, o0, on);
    const auto indices = m.read_rows<std::int32_t>(m.indices, PredType::NATIVE_INT32, o0, on);
    const auto difficult = m.read_rows<std::uint8_t>(m.difficult, PredType::NATIVE_UINT8, o0, on);
    const auto relations = m.read_rows<std::int8_t>(m.relations, PredType::NATIVE_INT8, r0, rn);
    const auto grasps = m.read_rows<float>(m.grasps, PredType::NATIVE_FLOAT, g0, gn);
    const auto gobj = m.read_rows<std::int32_t>(m.grasp_objects, PredType::NATIVE_INT32, g0, gn);
    const auto gidx = m.read_rows<std::int32_t>(m.grasp_indices, PredType::NATIVE_INT32, g0, gn);

    const int size = m.image_size;
    const std::size_t image_bytes = static_cast<std::size_t>(size) * size * 3;
    for (std::size_t k = 0; k < count; ++k) {
      TensorSample s;
      s.id = ids[k];
      s.width = widths[k];
      s.height = heights[k];
      s.image = cv::Mat(size, size, CV_8UC3);
      std::memcpy(s.image.data, pixels.data() + k * image_bytes, image_bytes);
      const auto a = static_cast<std::size_t>(oo[k] - oo[0]);
      const auto b = static_cast<std::size_t>(oo[k + 1] - oo[0]);
      for (std::size_t j = a; j < b; ++j) {
        s.boxes.push_back({boxes[4 * j], boxes[4 * j + 1], boxes[4 * j + 2], boxes[4 * j + 3]});
        s.classes.push_back(classes[j]);
        s.indices.push_back(indices[j]);
        s.difficult.push_back(difficult[j]);
      }
      const auto ra = static_cast<std::size_t>(ro[k] - ro[0]);
      const auto rb = static_cast<std::size_t>(ro[k + 1] - ro[0]);
      if (rb - ra != (b - a) * (b - a)) m.fail("image " + s.id + ": relation matrix of wrong size");
      s.relations.assign(relations.begin() + static_cast<std::ptrdiff_t>(ra),
                         relations.begin() + static_cast<std::ptrdiff_t>(rb));
      const auto ga = static_cast<std::size_t>(go[k] - go[0]);
      const auto gb = static_cast<std::size_t>(go[k + 1] - go[0]);
      for (std::size_t j = ga; j < gb; ++j) {
        std::array<float, 8> corners{};
        std::copy_n(grasps.begin() + static_cast<std::ptrdiff_t>(8 * j), 8, corners.begin());
        s.grasps.push_back(corners);
        s.grasp_objects.push_back(gobj[j]);
        s.grasp_indices.push_back(gidx[j]);
      }
      out.samples.push_back(std::move(s));
    }
  } catch (const H5::Exception& e) {
    m.fail("cannot read: " + e.getDetailMsg());
  }
  return out;
}

}  // namespace vmrd
