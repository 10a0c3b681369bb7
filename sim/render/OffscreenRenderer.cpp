#include "sim/render/OffscreenRenderer.h"
#include "core/common/Error.h"
#include "sim/render/EglContext.h"
#include "sim/render/ShapeSource.h"
#include "sim/render/VtkOutputFilter.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

namespace adarpg::sim {

namespace {

// Clipping planes are fixed so that the z-buffer converts to metres the same way every frame.
constexpr double kNear = 0.05;
constexpr double kFar = 6.0;
// Three bytes of (id + 1): zero stays free for the background.
constexpr std::int64_t kMaxId = (std::int64_t(1) << 24) - 2;

template <class T>
using Ptr = vtkSmartPointer<T>;
template <class T>
Ptr<T> make() {
  return Ptr<T>::New();
}

void encodeId(std::int32_t id, double rgb[3]) {
  const auto code = static_cast<std::uint32_t>(id) + 1u;
  rgb[0] = double(code & 0xFFu) / 255.0;
  rgb[1] = double((code >> 8) & 0xFFu) / 255.0;
  rgb[2] = double((code >> 16) & 0xFFu) / 255.0;
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

} // namespace

struct OffscreenRenderer::Impl {
  int width = 0, height = 0;
  std::unique_ptr<EglContext> egl; ///< first in, last out: the GL objects below need it

  Ptr<vtkGenericOpenGLRenderWindow> window;
  Ptr<vtkRenderer> renderer;
  Ptr<vtkCamera> camera;
  Ptr<vtkUnsignedCharArray> pixels;
  std::vector<float> zbuffer;

  // The lit actors (one per colour and texture of a mesh's materials) and the flat id actor of
  // a shape have their own mappers, so neither pass changes the other's shader state; all
  // follow one transform.
  struct ShapeActors {
    std::vector<Ptr<vtkActor>> lit;
    Ptr<vtkActor> flat;
    Ptr<vtkTransform> transform;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity(); // origin (and cylinder axis fix)
  };
  struct LinkActors {
    std::int32_t id = -1;
    std::vector<ShapeActors> shapes;
  };
  std::vector<LinkActors> links;
  std::vector<LinkLabel> labels;
  /// One VTK texture per image, however many materials use it, kept from one setLinks() to the
  /// next while the links still use it (the camera sets its links every frame; an image is
  /// uploaded to GL once).
  using Textures = std::map<const MeshTexture*, std::pair<std::shared_ptr<const MeshTexture>, Ptr<vtkTexture>>>;
  Textures textures;

  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();
  double verticalFovDeg = 60.0;
  bool calibrated = false; ///< setCamera(): K below, an explicit projection
  Intrinsics K;

  void createPipeline();
  void clearActors();
  void setPass(bool ids);
  void readRgb(std::vector<std::uint8_t>& out);
};

void OffscreenRenderer::Impl::createPipeline() {
  window = make<vtkGenericOpenGLRenderWindow>();
  window->SetOwnContext(false);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // id codes must not be blended at edges
  auto errors = make<vtkCallbackCommand>();
  errors->SetCallback(onWindowError);
  window->AddObserver(vtkCommand::ErrorEvent, errors);
  window->SetSize(width, height);
  window->InitializeFromCurrentContext();
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);

  renderer = make<vtkRenderer>();
  // Without VTK's OpenGL overrides (module autoinit not run yet) nothing would be drawn.
  if (!renderer->IsA("vtkOpenGLRenderer"))
    throw Error("camera", "headless rendering: VTK's OpenGL2 rendering backend is not "
                          "registered (vtk_module_autoinit missing for this target)");
  renderer->SetUseFXAA(false);
  renderer->SetUseDepthPeeling(false);
  renderer->GradientBackgroundOff();
  renderer->SetAutomaticLightCreation(false);
  renderer->TwoSidedLightingOn();
  // A headlight keeps every visible face lit; a key light from the viewer's upper left gives
  // the tabletop readable shading (camera lights follow the view, whatever "up" the scene uses).
  auto head = make<vtkLight>();
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.55);
  renderer->AddLight(head);
  auto key = make<vtkLight>();
  key->SetLightTypeToCameraLight();
  key->SetPosition(-0.6, 1.0, 0.8);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  key->SetIntensity(0.5);
  renderer->AddLight(key);

  camera = make<vtkCamera>();
  renderer->SetActiveCamera(camera); // our own camera: VTK never auto-resets it
  window->AddRenderer(renderer);
  pixels = make<vtkUnsignedCharArray>();
  zbuffer.resize(static_cast<std::size_t>(width) * height);
}

void OffscreenRenderer::Impl::clearActors() {
  renderer->RemoveAllViewProps();
  links.clear();
}

void OffscreenRenderer::Impl::setPass(bool ids) {
  for (auto& l : links)
    for (auto& s : l.shapes) {
      for (auto& lit : s.lit) lit->SetVisibility(!ids);
      s.flat->SetVisibility(ids);
    }
  if (ids)
    renderer->SetBackground(0.0, 0.0, 0.0);
  else
    renderer->SetBackground(0.86, 0.87, 0.89);
}

void OffscreenRenderer::Impl::readRgb(std::vector<std::uint8_t>& out) {
  window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0);
  const unsigned char* src = pixels->GetPointer(0);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  out.resize(row * height);
  for (int y = 0; y < height; ++y) // VTK's first row is the bottom one
    std::memcpy(out.data() + row * y, src + row * (height - 1 - y), row);
}

OffscreenRenderer::OffscreenRenderer(int width, int height) : d(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error("camera", "invalid render size " + std::to_string(width) + "x" + std::to_string(height));
  d->width = width;
  d->height = height;
  installOutputFilter();
  d->egl = std::make_unique<EglContext>();
  try {
    CurrentContext current(*d->egl);
    d->createPipeline();
  } catch (...) {
    d->renderer = nullptr; // free GL objects while the context is still current
    d->window = nullptr;
    d->egl.reset();
    throw;
  }
  setView(Eigen::Vector3d(0, -1, 1), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 60.0);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!d || !d->egl) return;
  // GL objects must be deleted with their context current.
  try {
    CurrentContext current(*d->egl);
    d->clearActors();
    d->textures.clear();
    d->window->Finalize();
    d->renderer = nullptr;
    d->window = nullptr;
  } catch (const Error&) {
    // Current on another thread: the GL objects go with the context.
  }
  d->egl.reset();
}

void OffscreenRenderer::setLinks(const std::vector<VisualLink>& links) {
  for (const auto& link : links) {
    if (link.id < 0 || link.id > kMaxId)
      throw Error("camera", "visual link '" + link.name + "' has id " + std::to_string(link.id) +
                                ": ids must lie in 0.." + std::to_string(kMaxId));
    for (const auto& s : link.shapes) {
      const bool ok = s.kind == VisualShape::Kind::Box || s.kind == VisualShape::Kind::Mesh
                          ? positive(s.size.x()) && positive(s.size.y()) && positive(s.size.z())
                      : s.kind == VisualShape::Kind::Cylinder ? positive(s.size.x()) && positive(s.size.y())
                                                              : positive(s.size.x());
      if (!ok)
        throw Error("camera", "visual link '" + link.name +
                                  "' has a shape with a size that is "
                                  "not positive");
      if (s.kind == VisualShape::Kind::Mesh && (!s.mesh || s.mesh->triangles.empty()))
        throw Error("camera", "visual link '" + link.name + "' has a mesh without triangles");
    }
  }

  CurrentContext current(*d->egl); // old actors free GL buffers
  d->clearActors();
  d->labels.clear();
  Impl::Textures previous;
  previous.swap(d->textures);
  for (const auto& link : links) {
    d->labels.push_back(LinkLabel{link.id, link.name});
    Impl::LinkActors la;
    la.id = link.id;
    double code[3];
    encodeId(link.id, code);
    for (const auto& s : link.shapes) {
      Impl::ShapeActors sa;
      sa.local = s.origin;
      Ptr<vtkAlgorithm> source = shapeSource(s, sa.local);
      source->Update();
      sa.transform = make<vtkTransform>();

      const std::vector<ShapeSurface> surfaces = materialSurfaces(s);
      if (surfaces.empty()) sa.lit.push_back(litActor(source->GetOutputPort(), nullptr, s.rgb, nullptr, sa.transform));
      for (const auto& surface : surfaces) {
        vtkTexture* texture = nullptr;
        if (const MeshTexture* t = surface.texture.get()) {
          auto& slot = d->textures[t];
          if (!slot.second) {
            const auto kept = previous.find(t);
            slot = kept != previous.end() ? kept->second : Impl::Textures::mapped_type{surface.texture, textureOf(*t)};
          }
          texture = slot.second;
        }
        sa.lit.push_back(litActor(nullptr, surface.polys, surface.rgb, texture, sa.transform, surface.frontOnly));
      }

      auto flatMapper = make<vtkPolyDataMapper>();
      flatMapper->SetInputConnection(source->GetOutputPort());
      flatMapper->ScalarVisibilityOff();
      sa.flat = make<vtkActor>();
      sa.flat->SetMapper(flatMapper);
      sa.flat->SetUserTransform(sa.transform);
      auto* fp = sa.flat->GetProperty();
      // Unlit output is ambient*ambientColor + diffuse*diffuseColor: only the code survives.
      fp->LightingOff();
      fp->SetColor(code);
      fp->SetAmbientColor(code);
      fp->SetAmbient(1.0);
      fp->SetDiffuse(0.0);
      fp->SetSpecular(0.0);
      fp->SetOpacity(1.0);
      fp->SetInterpolationToFlat();

      for (auto& lit : sa.lit) d->renderer->AddActor(lit);
      d->renderer->AddActor(sa.flat);
      la.shapes.push_back(std::move(sa));
    }
    d->links.push_back(std::move(la));
  }
}

void OffscreenRenderer::setView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                                double verticalFovDeg) {
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    throw Error("camera", "the camera view has a non-finite eye, target or up vector");
  if (!(verticalFovDeg > 1.0 && verticalFovDeg < 170.0))
    throw Error("camera", "vertical field of view " + std::to_string(verticalFovDeg) + " deg is outside 1..170 deg");
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() < 1e-9) throw Error("camera", "the camera eye and target coincide");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-6 * up.norm() || up.norm() < 1e-12)
    throw Error("camera", "the camera up vector is parallel to the viewing direction");

  // OpenCV camera frame: x right, y down (y = z cross x), z forward.
  Eigen::Matrix3d R;
  R.col(0) = x.normalized();
  R.col(2) = z;
  R.col(1) = z.cross(R.col(0));
  d->T_world_cam = Eigen::Isometry3d::Identity();
  d->T_world_cam.linear() = R;
  d->T_world_cam.translation() = eye;
  d->verticalFovDeg = verticalFovDeg;
  d->calibrated = false;
  d->camera->SetUseExplicitProjectionTransformMatrix(false);

  // vtkCamera holds no GL resources, so no context is needed here.
  d->camera->SetPosition(eye.data());
  d->camera->SetFocalPoint(target.data());
  const Eigen::Vector3d vtkUp = -R.col(1); // VTK's view up is the image's upward direction
  d->camera->SetViewUp(vtkUp.data());
  d->camera->SetViewAngle(verticalFovDeg);
  d->camera->SetClippingRange(kNear, kFar);
}

void OffscreenRenderer::setCamera(const Intrinsics& K, const Eigen::Isometry3d& T_world_cam) {
  if (K.width != d->width || K.height != d->height)
    throw Error("camera", "the camera is " + std::to_string(K.width) + "x" + std::to_string(K.height) +
                              ", the renderer " + std::to_string(d->width) + "x" + std::to_string(d->height));
  if (!positive(K.fx) || !positive(K.fy) || !std::isfinite(K.cx) || !std::isfinite(K.cy))
    throw Error("camera", "the camera intrinsics need positive focal lengths and a finite principal point");
  if (!T_world_cam.matrix().allFinite()) throw Error("camera", "the camera pose is not finite");
  const Eigen::Matrix3d R = T_world_cam.linear();
  const Eigen::Vector3d eye = T_world_cam.translation(), forward = R.col(2), vtkUp = -R.col(1);
  d->camera->SetPosition(eye.data());
  const Eigen::Vector3d focal = eye + forward;
  d->camera->SetFocalPoint(focal.data());
  d->camera->SetViewUp(vtkUp.data());
  d->camera->SetClippingRange(kNear, kFar);
  // OpenGL's projection of the pinhole: eye coordinates (x right, y up, looking down -z) to clip
  // coordinates, pixel rows counted from the top, the z range the depth read-back assumes.
  const double w = d->width, h = d->height;
  const double P[16] = {2 * K.fx / w,
                        0,
                        1 - 2 * K.cx / w,
                        0,
                        0,
                        2 * K.fy / h,
                        2 * K.cy / h - 1,
                        0,
                        0,
                        0,
                        -(kFar + kNear) / (kFar - kNear),
                        -2 * kFar * kNear / (kFar - kNear),
                        0,
                        0,
                        -1,
                        0};
  auto m = make<vtkMatrix4x4>();
  m->DeepCopy(P);
  d->camera->SetExplicitProjectionTransformMatrix(m);
  d->camera->SetUseExplicitProjectionTransformMatrix(true);
  d->calibrated = true;
  d->K = K;
  d->T_world_cam = T_world_cam;
}

Frame OffscreenRenderer::render(const std::function<Eigen::Isometry3d(std::int32_t)>& linkPose) {
  const int w = d->width, h = d->height;
  const std::size_t n = static_cast<std::size_t>(w) * h;

  // Poses first: a throwing callback leaves the GL state untouched.
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(d->links.size());
  for (const auto& l : d->links) poses.push_back(linkPose ? linkPose(l.id) : Eigen::Isometry3d::Identity());

  Frame f;
  f.width = w;
  f.height = h;
  f.labels = d->labels;
  f.T_world_cam = d->T_world_cam;
  const double fy = (h / 2.0) / std::tan(d->verticalFovDeg * M_PI / 360.0);
  f.K.fx = fy;
  f.K.fy = fy;
  f.K.cx = w / 2.0;
  f.K.cy = h / 2.0;
  f.K.width = w;
  f.K.height = h;
  if (d->calibrated) f.K = d->K;

  CurrentContext current(*d->egl);
  d->window->SetIsCurrent(true);
  d->window->SetReadyForRendering(true);

  for (std::size_t i = 0; i < d->links.size(); ++i)
    for (auto& s : d->links[i].shapes) {
      const Eigen::Isometry3d T = poses[i] * s.local;
      // vtkTransform takes row-major elements.
      const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = T.matrix();
      s.transform->SetMatrix(m.data());
    }
  d->camera->SetClippingRange(kNear, kFar);

  // Lit colour pass.
  d->setPass(false);
  d->window->Render();
  d->readRgb(f.rgb);

  // Flat id pass; the depth is the same geometry, read from here.
  d->setPass(true);
  d->window->Render();
  std::vector<std::uint8_t> codes;
  d->readRgb(codes);
  d->window->GetZbufferData(0, 0, w - 1, h - 1, d->zbuffer.data());
  d->setPass(false);

  f.linkIds.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* c = codes.data() + 3 * i;
    const std::uint32_t code = std::uint32_t(c[0]) | (std::uint32_t(c[1]) << 8) | (std::uint32_t(c[2]) << 16);
    f.linkIds[i] = static_cast<std::int32_t>(code) - 1;
  }

  // Window z in [0, 1] back to eye-space distance along the optical axis.
  double range[2];
  d->camera->GetClippingRange(range);
  const double zn = range[0], zf = range[1];
  const float nan = std::numeric_limits<float>::quiet_NaN();
  f.depth.resize(n);
  for (int y = 0; y < h; ++y) {
    const float* src = d->zbuffer.data() + static_cast<std::size_t>(h - 1 - y) * w;
    float* dst = f.depth.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const double zb = src[x];
      if (zb >= 1.0) {
        dst[x] = nan;
        continue;
      }
      const double ndc = 2.0 * zb - 1.0;
      dst[x] = static_cast<float>(2.0 * zn * zf / (zf + zn - ndc * (zf - zn)));
    }
  }
  return f;
}

} // namespace adarpg::sim
