#include "avatar_scene.h"

#include <cmath>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

namespace aubs::render {

using avatar::Avatar;
using avatar::FacePose;

struct AvatarScene::Part {
    int node = 0, mesh = 0, primitive = 0;
    int eye = -1;  // 0 left, 1 right
    bool turnsWithHead = true;
    Eigen::Vector3f eyeCentre = Eigen::Vector3f::Zero();
    uint64_t version = 0;
    vtkSmartPointer<vtkFloatArray> points, normals, errors;
    vtkSmartPointer<vtkPolyData> poly;
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    vtkSmartPointer<vtkActor> actor;
};

double linearToSrgb(double c)
{
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

namespace {

// Which eye a node draws, from its (or its mesh's) name: "eyeLeft", "EyeLeft", "LeftEye",
// "eye_L", "Eye.R" ... Lashes, brows and lids are not eyeballs.
int eyeSide(const QString &raw)
{
    const QString n = raw.toLower();
    if (!n.contains(QLatin1String("eye")) || n.contains(QLatin1String("lash")) || n.contains(QLatin1String("brow")) ||
        n.contains(QLatin1String("lid")))
        return -1;
    if (n.contains(QLatin1String("left")) || n.endsWith(QLatin1String("_l")) || n.endsWith(QLatin1String(".l")))
        return 0;
    if (n.contains(QLatin1String("right")) || n.endsWith(QLatin1String("_r")) || n.endsWith(QLatin1String(".r")))
        return 1;
    return -1;
}

vtkSmartPointer<vtkFloatArray> wrap(const std::vector<Eigen::Vector3f> &v, const char *name)
{
    auto a = vtkSmartPointer<vtkFloatArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(3);
    // The evaluator owns the memory and never reallocates it; VTK only reads it (save = 1).
    a->SetArray(const_cast<float *>(v.front().data()), vtkIdType(v.size() * 3), 1);
    return a;
}

vtkSmartPointer<vtkTexture> makeTexture(const cv::Mat &rgba)
{
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(rgba.cols, rgba.rows, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    // Image row 0 goes to VTK row 0, so glTF's (u, v) with v down from the top index it directly.
    auto *dst = static_cast<unsigned char *>(image->GetScalarPointer());
    for (int r = 0; r < rgba.rows; ++r)
        std::memcpy(dst + size_t(r) * size_t(rgba.cols) * 4, rgba.ptr(r), size_t(rgba.cols) * 4);
    auto tex = vtkSmartPointer<vtkTexture>::New();
    tex->SetInputData(image);
    tex->InterpolateOn();
    tex->MipmapOn();
    tex->SetColorModeToDirectScalars();
    return tex;
}

void toVtk(const Eigen::Affine3f &t, vtkMatrix4x4 *m)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m->SetElement(r, c, double(t.matrix()(r, c)));
}

Eigen::Affine3f rotationAbout(const Eigen::Vector3f &pivot, const Eigen::Matrix3f &r)
{
    Eigen::Affine3f t = Eigen::Affine3f::Identity();
    t.translate(pivot).rotate(r).translate(-pivot);
    return t;
}

// Live Link Face's signs (face_pose.h): yaw positive toward the character's right (-x), pitch
// positive down, roll positive tilting the top toward the character's right.
Eigen::Matrix3f headRotation(float yaw, float pitch, float roll)
{
    return (Eigen::AngleAxisf(-yaw, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitX()) *
            Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitZ()))
        .toRotationMatrix();
}

}  // namespace

AvatarScene::AvatarScene(const Avatar &avatar) : m_avatar(avatar), m_evaluator(avatar)
{
    std::vector<vtkSmartPointer<vtkTexture>> textures(avatar.textures.size());
    for (size_t i = 0; i < avatar.textures.size(); ++i)
        if (!avatar.textures[i].empty())
            textures[i] = makeTexture(avatar.textures[i]);

    for (size_t n = 0; n < avatar.nodes.size(); ++n) {
        const avatar::Node &node = avatar.nodes[n];
        if (node.mesh < 0)
            continue;
        const avatar::Mesh &mesh = avatar.meshes[size_t(node.mesh)];
        int eye = eyeSide(node.name);
        if (eye < 0)
            eye = eyeSide(mesh.name);
        Eigen::AlignedBox3f eyeBox;
        for (const avatar::Primitive &p : mesh.primitives)
            for (const Eigen::Vector3f &v : p.positions)
                eyeBox.extend(node.world * v);
        for (size_t i = 0; i < mesh.primitives.size(); ++i) {
            const avatar::Primitive &prim = mesh.primitives[i];
            if (prim.positions.empty() || prim.triangles.empty())
                continue;
            auto part = std::make_unique<Part>();
            part->node = int(n);
            part->mesh = node.mesh;
            part->primitive = int(i);
            part->eye = eye;
            part->eyeCentre = eyeBox.center();
            part->points = wrap(m_evaluator.positions(node.mesh, int(i)), "positions");
            part->normals = wrap(m_evaluator.normals(node.mesh, int(i)), "Normals");
            auto points = vtkSmartPointer<vtkPoints>::New();
            points->SetData(part->points);
            const vtkIdType triangles = vtkIdType(prim.triangles.size() / 3);
            auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
            auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
            offsets->SetNumberOfValues(triangles + 1);
            connectivity->SetNumberOfValues(triangles * 3);
            for (vtkIdType t = 0; t <= triangles; ++t)
                offsets->SetValue(t, 3 * t);
            for (vtkIdType k = 0; k < triangles * 3; ++k)
                connectivity->SetValue(k, vtkIdType(prim.triangles[size_t(k)]));
            auto cells = vtkSmartPointer<vtkCellArray>::New();
            cells->SetData(offsets, connectivity);
            part->poly = vtkSmartPointer<vtkPolyData>::New();
            part->poly->SetPoints(points);
            part->poly->SetPolys(cells);
            part->poly->GetPointData()->SetNormals(part->normals);

            part->mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
            part->mapper->SetInputData(part->poly);
            part->mapper->ScalarVisibilityOff();
            part->actor = vtkSmartPointer<vtkActor>::New();
            part->actor->SetMapper(part->mapper);
            vtkProperty *prop = part->actor->GetProperty();
            const avatar::Material mat = prim.material >= 0 ? avatar.materials[size_t(prim.material)] : avatar::Material{};
            prop->SetColor(linearToSrgb(mat.baseColor[0]), linearToSrgb(mat.baseColor[1]), linearToSrgb(mat.baseColor[2]));
            prop->SetOpacity(mat.blend ? double(mat.baseColor[3]) : 1.0);
            prop->SetAmbient(0.08);
            prop->SetDiffuse(0.9);
            prop->SetSpecular(0.45 * (1.0 - double(mat.roughness)));
            prop->SetSpecularPower(8.0 + 50.0 * (1.0 - double(mat.roughness)));
            prop->SetInterpolationToPhong();
            // glTF: single-sided materials are not seen from behind; culling also halves the
            // triangles software OpenGL rasterises.
            prop->SetBackfaceCulling(!mat.doubleSided);
            if (mat.baseColorTexture >= 0 && !prim.texcoords.empty() && textures[size_t(mat.baseColorTexture)]) {
                auto uv = vtkSmartPointer<vtkFloatArray>::New();
                uv->SetNumberOfComponents(2);
                uv->SetNumberOfTuples(vtkIdType(prim.texcoords.size()));
                for (size_t v = 0; v < prim.texcoords.size(); ++v)
                    uv->SetTuple2(vtkIdType(v), prim.texcoords[v].x(), prim.texcoords[v].y());
                part->poly->GetPointData()->SetTCoords(uv);
                part->actor->SetTexture(textures[size_t(mat.baseColorTexture)]);
            }
            m_parts.push_back(std::move(part));
        }
    }
    // The neck of the head (a figure's head, not its whole body).
    const Eigen::AlignedBox3f box = avatar.faceBounds();
    if (avatar.isFigure())
        for (const auto &p : m_parts)
            p->turnsWithHead = p->eye >= 0 || avatar.meshHasArkitTargets(p->mesh);
    m_headPivot = box.isEmpty() ? Eigen::Vector3f::Zero()
                                : Eigen::Vector3f(box.center().x(), box.min().y() + 0.2f * box.sizes().y(), box.center().z());
    m_errorColours = vtkSmartPointer<vtkLookupTable>::New();
    m_errorColours->SetHueRange(0.667, 0.0);  // blue (no error) to red (maxError)
    m_errorColours->SetSaturationRange(0.85, 0.85);
    m_errorColours->SetValueRange(0.95, 0.95);
    m_errorColours->Build();
    updateTransforms();
}

AvatarScene::~AvatarScene() = default;

void AvatarScene::addTo(vtkRenderer *renderer) const
{
    for (const auto &p : m_parts)
        renderer->AddActor(p->actor);
}

void AvatarScene::removeFrom(vtkRenderer *renderer) const
{
    for (const auto &p : m_parts)
        renderer->RemoveActor(p->actor);
}

void AvatarScene::setPose(const FacePose &pose)
{
    m_evaluator.apply(pose.weights);
    m_pose = pose;
    for (const auto &p : m_parts) {
        const uint64_t v = m_evaluator.version(p->mesh, p->primitive);
        if (v != p->version) {
            p->version = v;
            p->points->Modified();
            p->normals->Modified();
            p->poly->Modified();
        }
    }
    updateTransforms();
    if (m_errorReference)
        updateErrorColours();
}

void AvatarScene::updateTransforms()
{
    const Eigen::Affine3f head = rotationAbout(m_headPivot, headRotation(m_pose.headYaw, m_pose.headPitch, m_pose.headRoll));
    for (const auto &p : m_parts) {
        // A figure's body stays put while its head turns; a head model turns whole.
        Eigen::Affine3f t = p->turnsWithHead ? head : Eigen::Affine3f::Identity();
        if (p->eye >= 0) {
            float yaw = 0.f, pitch = 0.f;
            avatar::eyeAngles(m_pose, p->eye == 0, yaw, pitch);
            t = t * rotationAbout(p->eyeCentre, headRotation(yaw, pitch, 0.f));
        }
        t = t * m_avatar.nodes[size_t(p->node)].world;
        vtkMatrix4x4 *m = p->actor->GetUserMatrix();
        if (!m) {
            auto fresh = vtkSmartPointer<vtkMatrix4x4>::New();
            p->actor->SetUserMatrix(fresh);
            m = fresh;
        }
        toVtk(t, m);
        m->Modified();
    }
}

void AvatarScene::showErrorAgainst(const AvatarScene *reference, float maxError)
{
    m_errorReference = reference && &reference->m_avatar == &m_avatar ? reference : nullptr;
    m_maxError = maxError > 0.f ? maxError : 1e-3f;
    for (const auto &p : m_parts) {
        if (m_errorReference) {
            if (!p->errors) {
                p->errors = vtkSmartPointer<vtkFloatArray>::New();
                p->errors->SetName("displacement error");
                p->errors->SetNumberOfTuples(p->points->GetNumberOfTuples());
            }
            p->poly->GetPointData()->SetScalars(p->errors);
            p->mapper->SetLookupTable(m_errorColours);
            p->mapper->SetScalarRange(0.0, double(m_maxError));
            p->mapper->InterpolateScalarsBeforeMappingOn();
            p->mapper->ScalarVisibilityOn();
        } else {
            p->mapper->ScalarVisibilityOff();
        }
    }
    if (m_errorReference)
        updateErrorColours();
}

void AvatarScene::updateErrorColours()
{
    for (size_t i = 0; i < m_parts.size(); ++i) {
        const Part &p = *m_parts[i];
        const auto &mine = m_evaluator.positions(p.mesh, p.primitive);
        const auto &theirs = m_errorReference->m_evaluator.positions(p.mesh, p.primitive);
        const Eigen::Matrix3f scale = m_avatar.nodes[size_t(p.node)].world.linear();
        float *out = p.errors->GetPointer(0);
        for (size_t v = 0; v < mine.size(); ++v)
            out[v] = (scale * (mine[v] - theirs[v])).norm();
        p.errors->Modified();
    }
}

float AvatarScene::maxErrorAgainst(const AvatarScene &reference) const
{
    float worst = 0.f;
    for (const auto &p : m_parts) {
        const auto &mine = m_evaluator.positions(p->mesh, p->primitive);
        const auto &theirs = reference.m_evaluator.positions(p->mesh, p->primitive);
        const Eigen::Matrix3f scale = m_avatar.nodes[size_t(p->node)].world.linear();
        for (size_t v = 0; v < mine.size() && v < theirs.size(); ++v)
            worst = std::max(worst, (scale * (mine[v] - theirs[v])).norm());
    }
    return worst;
}

}  // namespace aubs::render
